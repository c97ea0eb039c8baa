//! `graspkit quality`: score a grasp given as contacts in a JSON file.

use crate::error::{CliResult, emit, print_json};
use clap::Args;
use graspkit::quality::quality_of_file;
use std::path::PathBuf;

#[derive(Args)]
#[command(
    after_help = "CONTACTS.json (normals point into the object; torque_scale is 1/rho):\n  \
{\"center_of_mass\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"torque_scale\": 12.5, \"mu\": 0.5, \"edges\": 8,\n   \
\"contacts\": [{\"point\": {\"x\": 0.04, \"y\": 0, \"z\": 0}, \"normal\": {\"x\": -1, \"y\": 0, \"z\": 0}}, ...]}\n\n\
Examples:\n  graspkit quality grasp.json\n  graspkit quality grasp.json --mu 0.3 --edges 16 --json"
)]
pub struct QualityArgs {
    /// Contacts file (JSON), see below.
    pub file: PathBuf,
    /// Friction coefficient for every contact (overrides the file; default 0.5).
    #[arg(long)]
    pub mu: Option<f64>,
    /// Friction cone edges (overrides the file; default 8).
    #[arg(long)]
    pub edges: Option<usize>,
    /// Print machine-readable JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: QualityArgs) -> CliResult {
    let q = quality_of_file(&a.file, a.mu, a.edges)?;
    if a.json {
        return print_json(&q);
    }
    emit(&q.to_string())
}
