//! `graspkit select`: rank an object's stored grasps for a robot and a scene.

use crate::error::{CliResult, emit, print_json};
use crate::values::at_least_one;
use clap::Args;
use graspkit::select::{SceneOrigin, SelectRequest, SelectionService, read_pose_file, read_scene};
use std::path::{Path, PathBuf};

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
    /// The scene object that is the object itself (its name in the scene file): the hand
    /// may touch it at the grasp, and a motion-plan filter carries it on the lift.
    #[arg(long, value_name = "NAME")]
    pub target: Option<String>,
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
        target: a.target.clone(),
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
    for note in &r.notes {
        eprintln!("note: {note}");
    }
    Ok(())
}
