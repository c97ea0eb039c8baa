//! `graspkit view`: the grasp viewer, a web page over a grasp database (or one grasp file)
//! with review by eye and replays of recorded runs (docs/viewer.md).

use crate::error::CliResult;
use crate::values::named;
use clap::Args;
use graspkit::view::{ViewSource, Viewer, ViewerOptions};
use graspkit_service::{Listen, LogFormat, ServeOptions, Token};
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit view --db grasps.db                      # then open http://127.0.0.1:8090/
  graspkit view --db grasps.db --mesh-dir meshes --replay lift.json
  graspkit view --object bottle.stl --grasps bottle.grasps.json
  graspkit view --replay inhand.json

Keys: j / k or the arrow keys next / previous grasp, a accept, r reject, p pending, u undo,
c compare with the grasp shown, space play / pause a replay. Reviews go to the database at
once (graspkit db list shows them). With --token-file, open the page as
http://HOST:PORT/#token=THE-TOKEN. The page and its API answer only requests to
localhost unless --listen names another address.")]
pub struct ViewArgs {
    /// The grasp database to show and review.
    #[arg(long, conflicts_with_all = ["object", "grasps"])]
    pub db: Option<PathBuf>,
    /// Without a database: a grasp file to show (read only) ...
    #[arg(long, requires = "object", value_name = "FILE")]
    pub grasps: Option<PathBuf>,
    /// ... and its object's mesh.
    #[arg(long, requires = "grasps", value_name = "MESH")]
    pub object: Option<PathBuf>,
    /// The folder object meshes are read from (default: as the database names them, or
    /// beside it).
    #[arg(long, value_name = "DIR")]
    pub mesh_dir: Option<PathBuf>,
    /// A URDF gripper the grasps use (its sidecar beside it); repeat for more.
    #[arg(long, value_name = "FILE.urdf")]
    pub gripper_urdf: Vec<PathBuf>,
    /// A recorded run to replay (`simulate lift --record`, `inhand ... --record`, .json);
    /// repeat for more.
    #[arg(long, value_name = "RUN.json")]
    pub replay: Vec<PathBuf>,
    #[arg(long, default_value = "127.0.0.1:8090", value_name = "HOST:PORT")]
    pub listen: String,
    /// Require `Authorization: Bearer <token>` for the API, the token being this file's
    /// first line (at least 16 characters).
    #[arg(long, value_name = "FILE")]
    pub token_file: Option<PathBuf>,
    /// How request logs are written to stderr.
    #[arg(long, value_parser = named(&LogFormat::ALL), default_value = "off")]
    pub log_format: LogFormat,
}

pub fn run(a: ViewArgs) -> CliResult {
    let token = Token::from_flag(a.token_file.as_deref())?;
    let source = match (a.db, a.object, a.grasps) {
        (Some(db), _, _) => ViewSource::Database(db),
        (None, Some(object), Some(grasps)) => ViewSource::GraspFile { object, grasps },
        _ => ViewSource::Recordings,
    };
    let viewer = Arc::new(Viewer::open(&ViewerOptions {
        source,
        mesh_dir: a.mesh_dir,
        gripper_urdfs: a.gripper_urdf,
        replays: a.replay,
    })?);
    let options = ServeOptions {
        token,
        ..ServeOptions::default()
    };
    let loopback = graspkit_viewer::listens_on_loopback(&a.listen);
    let app = graspkit_viewer::router(viewer, options.clone(), loopback);
    let listen = Listen {
        address: a.listen,
        threads: Some(2),
        logs: a.log_format,
    };
    Ok(graspkit_service::run(
        &listen,
        "graspkit view",
        app,
        &options,
    )?)
}
