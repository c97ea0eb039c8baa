//! `graspkit select` and `graspkit serve`: rank an object's stored grasps for a robot and
//! a scene, once or as an HTTP service.

use crate::error::{CliResult, emit, print_json};
use crate::values::{at_least_one, threads};
use clap::Args;
use graspkit::select::{SceneOrigin, SelectRequest, SelectionService, read_pose_file, read_scene};
use graspkit::{Error, ErrorKind};
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit select --db grasps.db --object bottle --object-pose seen.json --config select.yaml
  graspkit select --db grasps.db --object bottle --object-pose seen.json --config select.yaml \\
      --scene table.yaml --top 5 --json

POSE.json is {\"position\": {x, y, z}, \"orientation\": {x, y, z, w}} in the robot's base frame
(X_BO for --object-pose; a grasp frame for --reference-pose). See docs/selection.md for the
configuration and scene formats.")]
pub struct SelectArgs {
    #[arg(long)]
    pub db: PathBuf,
    #[arg(long)]
    pub object: String,
    /// `X_BO`: the object frame in the robot's base frame.
    #[arg(long, value_name = "POSE.json")]
    pub object_pose: PathBuf,
    /// Robot, heuristics and mode (YAML).
    #[arg(long, value_name = "select.yaml")]
    pub config: PathBuf,
    /// Obstacles in the base frame (YAML).
    #[arg(long, value_name = "scene.yaml")]
    pub scene: Option<PathBuf>,
    /// The frame the distance scorers compare with (default: the grasp frame at the arm's
    /// current joints).
    #[arg(long, value_name = "POSE.json")]
    pub reference_pose: Option<PathBuf>,
    /// Gripper whose grasps to use (default: the database's gripper with most grasps of
    /// the object); a built-in name or a URDF.
    #[arg(long)]
    pub gripper: Option<String>,
    /// How many feasible grasps to report (mode best).
    #[arg(long, default_value_t = 5, value_parser = at_least_one)]
    pub top: usize,
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: SelectArgs) -> CliResult {
    let service = SelectionService::open(&a.db, &a.config)?;
    let req = SelectRequest {
        object: a.object.clone(),
        object_pose: read_pose_file(&a.object_pose)?,
        scene: a.scene.as_deref().map(read_scene).transpose()?,
        reference_pose: a
            .reference_pose
            .as_deref()
            .map(read_pose_file)
            .transpose()?,
        gripper: a.gripper.clone(),
        top: a.top,
    };
    let scene_name = a.scene.as_ref().map(|p| p.display().to_string());
    let origin = a
        .scene
        .as_deref()
        .zip(scene_name.as_deref())
        .map(|(p, name)| SceneOrigin {
            dir: p.parent().unwrap_or(Path::new(".")),
            name,
        });
    let r = service.select(&req, origin)?;
    if a.json {
        return print_json(&r);
    }
    emit(&r.to_string())?;
    let ms = r.micros / 1000.0;
    match r.best {
        Some(id) => eprintln!(
            "best grasp: {id} of {} candidates ({ms:.2} ms)",
            r.candidates
        ),
        None => eprintln!(
            "no feasible grasp among {} candidates ({ms:.2} ms)",
            r.candidates
        ),
    }
    Ok(())
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit serve --db grasps.db --config select.yaml --listen 127.0.0.1:8080
  curl -s localhost:8080/health
  curl -s localhost:8080/objects
  curl -s -X POST localhost:8080/select -H 'content-type: application/json' \\
      -d '{\"object\": \"bottle\", \"object_pose\": {\"position\": {\"x\": 0.55, \"y\": 0, \"z\": 0.1}, \"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}}}'

The API is described in docs/openapi.yaml. SIGINT or SIGTERM stops the server after the
requests in flight.")]
pub struct ServeArgs {
    #[arg(long)]
    pub db: PathBuf,
    #[arg(long, value_name = "select.yaml")]
    pub config: PathBuf,
    #[arg(long, default_value = "127.0.0.1:8080", value_name = "HOST:PORT")]
    pub listen: String,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
}

pub fn serve(a: ServeArgs) -> CliResult {
    let service = Arc::new(SelectionService::open(&a.db, &a.config)?);
    let internal =
        |what: &str, e: std::io::Error| Error::new(ErrorKind::Internal, format!("{what}: {e}"));
    let mut rt = tokio::runtime::Builder::new_multi_thread();
    if let Some(t) = a.threads {
        rt.worker_threads(t);
    }
    let rt = rt
        .enable_all()
        .build()
        .map_err(|e| internal("cannot start the runtime", e))?;
    rt.block_on(async {
        let listener = tokio::net::TcpListener::bind(&a.listen)
            .await
            .map_err(|e| Error::bad_input(format!("--listen {}: {e}", a.listen)))?;
        let addr = listener
            .local_addr()
            .map_err(|e| internal("the listening socket", e))?;
        eprintln!("graspkit serve: listening on http://{addr}");
        graspkit_service::serve(listener, service)
            .await
            .map_err(|e| internal("the server failed", e))?;
        eprintln!("graspkit serve: stopped");
        Ok(())
    })
}
