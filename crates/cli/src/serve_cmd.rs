//! `graspkit serve`: the selection service.

use crate::error::{CliError, CliResult, input};
use crate::gripper_cmd::find;
use clap::Args;
use graspkit_selection::parse_config;
use graspkit_service::{AppState, serve};
use std::path::{Path, PathBuf};
use std::sync::Arc;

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
    #[arg(long)]
    pub threads: Option<usize>,
}

pub fn run(a: ServeArgs) -> CliResult {
    let name = a.config.display().to_string();
    let text = std::fs::read_to_string(&a.config).map_err(|e| input(format!("{name}: {e}")))?;
    let config = parse_config(&name, &text).map_err(input)?;
    let db = crate::db_cmd::open(&a.db)?;
    let dir = a.config.parent().unwrap_or(Path::new(".")).to_path_buf();
    // Check the configuration now (the arm, the tool) rather than on the first request.
    let probe = find("robotiq-2f85", None)?;
    graspkit_selection::Selector::new(&name, &config, probe, &dir).map_err(input)?;
    let state = Arc::new(AppState::new(
        db,
        config,
        name,
        dir,
        Box::new(|g: &str| find(g, None).map_err(|e| e.to_string())),
    ));
    let mut rt = tokio::runtime::Builder::new_multi_thread();
    if let Some(t) = a.threads {
        rt.worker_threads(t.max(1));
    }
    let rt = rt
        .enable_all()
        .build()
        .map_err(|e| CliError::Internal(e.into()))?;
    rt.block_on(async {
        let listener = tokio::net::TcpListener::bind(&a.listen)
            .await
            .map_err(|e| input(format!("--listen {}: {e}", a.listen)))?;
        let addr = listener
            .local_addr()
            .map_err(|e| CliError::Internal(e.into()))?;
        eprintln!("graspkit serve: listening on http://{addr}");
        serve(listener, state)
            .await
            .map_err(|e| CliError::Internal(e.into()))?;
        eprintln!("graspkit serve: stopped");
        Ok(())
    })
}
