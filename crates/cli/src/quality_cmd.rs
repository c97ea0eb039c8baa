//! `graspkit quality`: score a grasp given as contacts in a JSON file.

use crate::error::{CliResult, emit, input, print_json};
use clap::Args;
use graspkit_quality::{Contact, DEFAULT_EDGES, DEFAULT_MU, evaluate};
use graspkit_spatial::{Vec3, Xyz};
use serde::Deserialize;
use serde_json::json;
use std::fmt::Write as _;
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

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactsFile {
    center_of_mass: Xyz,
    torque_scale: f64,
    mu: Option<f64>,
    edges: Option<usize>,
    contacts: Vec<ContactEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactEntry {
    point: Xyz,
    normal: Xyz,
}

/// Largest edge count accepted: beyond this the cone is already a circle to 1e-4.
const MAX_EDGES: usize = 256;

pub fn run(a: QualityArgs) -> CliResult {
    let name = a.file.display().to_string();
    let text = std::fs::read_to_string(&a.file).map_err(|e| input(format!("{name}: {e}")))?;
    let file: ContactsFile =
        serde_json::from_str(&text).map_err(|e| input(format!("{name}: {e}")))?;
    let mu = a.mu.or(file.mu).unwrap_or(DEFAULT_MU);
    let edges = a.edges.or(file.edges).unwrap_or(DEFAULT_EDGES);
    if !(mu.is_finite() && mu >= 0.0) {
        return Err(input(format!(
            "{name}: mu must be a finite number >= 0, got {mu}"
        )));
    }
    if !(3..=MAX_EDGES).contains(&edges) {
        return Err(input(format!(
            "{name}: edges must be between 3 and {MAX_EDGES}, got {edges}"
        )));
    }
    if !(file.torque_scale.is_finite() && file.torque_scale > 0.0) {
        return Err(input(format!(
            "{name}: torque_scale must be a positive number (1/rho), got {}",
            file.torque_scale
        )));
    }
    if !file.center_of_mass.is_finite() {
        return Err(input(format!(
            "{name}: center_of_mass has a non-finite component"
        )));
    }
    let mut contacts = Vec::with_capacity(file.contacts.len());
    for (i, c) in file.contacts.iter().enumerate() {
        if !c.point.is_finite() {
            return Err(input(format!(
                "{name}: contacts[{i}].point has a non-finite component"
            )));
        }
        let n = Vec3::from(c.normal);
        let len = n.length();
        if !(len.is_finite() && len > 1e-12) {
            return Err(input(format!(
                "{name}: contacts[{i}].normal must be a non-zero finite vector"
            )));
        }
        contacts.push(Contact::new(c.point.into(), n, mu));
    }
    let q = evaluate(
        &contacts,
        file.center_of_mass.into(),
        file.torque_scale,
        edges,
    );
    if a.json {
        return print_json(&json!({
            "force_closure": q.force_closure,
            "epsilon": q.epsilon,
            "volume": q.volume,
            "wrenches": q.wrenches,
            "rank": q.rank,
        }));
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "contacts        {} (mu {mu}, {edges} cone edges)",
        contacts.len()
    );
    let _ = writeln!(out, "wrenches        {} (rank {})", q.wrenches, q.rank);
    let _ = writeln!(
        out,
        "force closure   {}",
        if q.force_closure { "yes" } else { "no" }
    );
    let _ = writeln!(out, "epsilon (L1)    {:.6}", q.epsilon);
    let _ = writeln!(out, "GWS volume      {:.6e}", q.volume);
    emit(&out)
}
