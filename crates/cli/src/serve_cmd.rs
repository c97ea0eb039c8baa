//! `graspkit serve`: selection as an HTTP/JSON service, reading only what the operator
//! configures here (docs/security.md).

use crate::error::{CliResult, usage};
use crate::values::{at_least_one, byte_size, named, positive, threads};
use clap::Args;
use graspkit::access::{Access, RequestLimits, ServicePolicy};
use graspkit::select::SelectionService;
use graspkit_service::{Listen, LogFormat, ServeOptions, Token};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit serve --db grasps.db --config select.yaml --listen 127.0.0.1:8080
  graspkit serve --db grasps.db --config select.yaml --mesh-dir shelf-meshes \\
      --gripper-urdf hands/my_hand.urdf --token-file /etc/graspkit/token
  curl -s localhost:8080/health
  curl -s localhost:8080/objects
  curl -s -X POST localhost:8080/select -H 'content-type: application/json' \\
      -d '{\"object\": \"bottle\", \"object_pose\": {\"position\": {\"x\": 0.55, \"y\": 0, \"z\": 0.1}, \"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}}}'

Requests may name built-in grippers and those given with --gripper-urdf, and scene
meshes inside --mesh-dir only (no mesh files without it). The API is described in
docs/openapi.yaml, the limits in docs/security.md. One log line per request goes to
stderr. SIGINT or SIGTERM stops the server after the requests in flight.")]
pub struct ServeArgs {
    /// The grasp database (read only; `db import` may write it while the server runs).
    #[arg(long)]
    pub db: PathBuf,
    /// The selection configuration: robot, tool, heuristics, mode (docs/selection.md).
    #[arg(long, value_name = "select.yaml")]
    pub config: PathBuf,
    #[arg(long, default_value = "127.0.0.1:8080", value_name = "HOST:PORT")]
    pub listen: String,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// The folder scene mesh paths are relative to; without it scenes hold boxes and
    /// cylinders only.
    #[arg(long, value_name = "DIR")]
    pub mesh_dir: Option<PathBuf>,
    /// A URDF gripper requests may name (its sidecar beside it); repeat for more.
    #[arg(long, value_name = "FILE.urdf")]
    pub gripper_urdf: Vec<PathBuf>,
    /// Require `Authorization: Bearer <token>`, the token being this file's first line
    /// (at least 16 characters). GET /health stays open.
    #[arg(long, value_name = "FILE")]
    pub token_file: Option<PathBuf>,
    /// Longest a request may take, seconds (503 past it).
    #[arg(long, default_value_t = 10.0, value_parser = positive, value_name = "SECONDS")]
    pub time_budget: f64,
    /// Longest a client may take to send a request's headers, seconds (then the
    /// connection is closed).
    #[arg(long, default_value_t = 10.0, value_parser = positive, value_name = "SECONDS")]
    pub header_timeout: f64,
    /// Most connections open at once (more wait to be accepted).
    #[arg(long, default_value_t = 1024, value_parser = at_least_one)]
    pub max_connections: usize,
    /// Largest `top` a request may ask for.
    #[arg(long, default_value_t = RequestLimits::default().max_top, value_parser = at_least_one)]
    pub max_top: usize,
    /// Most scene objects a request may hold.
    #[arg(long, default_value_t = RequestLimits::default().max_scene_objects, value_parser = at_least_one)]
    pub max_scene_objects: usize,
    /// Largest scene mesh file (bytes; K, M, G suffixes).
    #[arg(long, default_value = "16M", value_parser = byte_size, value_name = "SIZE")]
    pub max_mesh_size: u64,
    /// Most bytes of mesh files one request's scene may read in all (K, M, G suffixes).
    #[arg(long, default_value = "64M", value_parser = byte_size, value_name = "SIZE")]
    pub max_scene_mesh_size: u64,
    /// Database connections open at once (concurrent requests read on their own).
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub db_connections: u32,
    /// How request logs are written to stderr.
    #[arg(long, value_parser = named(&LogFormat::ALL), default_value = "text")]
    pub log_format: LogFormat,
}

pub fn serve(a: ServeArgs) -> CliResult {
    let seconds = |flag: &str, v: f64| {
        Duration::try_from_secs_f64(v).map_err(|e| usage(format!("--{flag} {v}: {e}")))
    };
    let time_budget = seconds("time-budget", a.time_budget)?;
    let header_timeout = seconds("header-timeout", a.header_timeout)?;
    let token = Token::from_flag(a.token_file.as_deref())?;
    let limits = RequestLimits {
        max_top: a.max_top,
        max_scene_objects: a.max_scene_objects,
        max_mesh_bytes: a.max_mesh_size,
        max_scene_mesh_bytes: a.max_scene_mesh_size,
    };
    let policy = ServicePolicy::new(a.mesh_dir.as_deref(), &a.gripper_urdf, limits)?;
    let service = Arc::new(SelectionService::open_with(
        &a.db,
        &a.config,
        Access::Service(policy),
        a.db_connections,
    )?);
    let options = ServeOptions {
        token,
        time_budget,
        header_timeout,
        max_connections: a.max_connections,
        ..ServeOptions::default()
    };
    let listen = Listen {
        address: a.listen,
        threads: a.threads,
        logs: a.log_format,
    };
    let app = graspkit_service::router(service, options.clone());
    Ok(graspkit_service::run(
        &listen,
        "graspkit serve",
        app,
        &options,
    )?)
}
