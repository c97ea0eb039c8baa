//! `graspkit simulate lift`: physics validation of stored grasps.

use crate::error::{CliResult, input, print_json};
use clap::{Args, Subcommand};
use graspkit_grasp_file::GraspFile;
use graspkit_simulation::object::DEFAULT_HULL_DIRECTIONS;
use graspkit_simulation::{LiftOptions, SimObject, SimSettings, lift_tests};
use parry3d_f64::math::Pose;
use serde_json::json;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum SimulateCommand {
    /// Lift test: close with bounded effort, lift 10 cm in 1 s, shake 2 s, hold 0.5 s.
    Lift(LiftArgs),
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit plan --object ball.stl --gripper robotiq-2f85 -o grasps.yaml
  graspkit simulate lift --object ball.stl --gripper robotiq-2f85 --grasps grasps.yaml
  graspkit simulate lift ... --json --record lift0.json --record-id 0

Each grasp starts with the open hand at its X_OG (gravity along -z of the object's mesh
frame, the object at rest). Parallel jaws squeeze with --force newtons each, other joints
with their effort limits. Verdicts: held (slip < 20 mm relative to the fingers),
penetrates at start (the open hand overlaps the object's hull by > 1 mm), closed on
nothing, slipped, dropped. Collision uses the object's convex hull simplified to 400
support points (concave parts are filled). The verdicts are the same with any --threads.")]
pub struct LiftArgs {
    #[arg(long)]
    pub object: PathBuf,
    /// Built-in gripper name or a .urdf file.
    #[arg(long)]
    pub gripper: String,
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    /// Grasp file (graspkit.grasps/1) of this object and gripper.
    #[arg(long)]
    pub grasps: PathBuf,
    /// Squeeze per jaw of a parallel-jaw gripper, newtons.
    #[arg(long, default_value_t = 40.0)]
    pub force: f64,
    /// Friction coefficient between hand and object.
    #[arg(long, default_value_t = 0.8)]
    pub mu: f64,
    /// Object mass, kg (default: from its volume at --density).
    #[arg(long)]
    pub mass: Option<f64>,
    /// kg/m³, used when --mass is not given.
    #[arg(long, default_value_t = 1000.0)]
    pub density: f64,
    /// Multiply the object's coordinates by S first.
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the trajectory of grasp --record-id (object and link poses over time, JSON).
    #[arg(long, value_name = "out.json")]
    pub record: Option<PathBuf>,
    #[arg(long, default_value_t = 0)]
    pub record_id: u64,
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: SimulateCommand) -> CliResult {
    match cmd {
        SimulateCommand::Lift(a) => lift(a),
    }
}

fn lift(a: LiftArgs) -> CliResult {
    let ok = a.force.is_finite()
        && a.force > 0.0
        && a.mu.is_finite()
        && a.mu >= 0.0
        && a.scale.is_finite()
        && a.scale > 0.0;
    if !ok {
        return Err(input("--force and --scale must be > 0 and --mu >= 0"));
    }
    if a.threads == Some(0) {
        return Err(input("--threads must be at least 1"));
    }
    if let Some(p) = &a.record
        && !p
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    {
        return Err(input(format!(
            "--record {}: only .json trajectories are written",
            p.display()
        )));
    }
    let mut mesh = graspkit_geometry::load_mesh(&a.object)?;
    if a.scale != 1.0 {
        mesh = mesh.scaled(a.scale);
    }
    let object_name = a.object.display().to_string();
    let object = SimObject::new(&mesh, a.mass, a.density, DEFAULT_HULL_DIRECTIONS)
        .map_err(|e| input(format!("{object_name}: {e}")))?;
    let g = crate::gripper_cmd::find(&a.gripper, a.sidecar.as_ref())?;
    let file = GraspFile::read(&a.grasps).map_err(input)?;
    if file.gripper.name != g.name {
        eprintln!(
            "warning: {}: the grasps are for '{}', simulating '{}'",
            a.grasps.display(),
            file.gripper.name,
            g.name
        );
    }
    let mut grasps = Vec::with_capacity(file.grasps.len());
    for r in &file.grasps {
        let rotation = r.pose.orientation.to_unit().map_err(|e| {
            input(format!(
                "{}: grasp {}: pose.orientation: {e}",
                a.grasps.display(),
                r.id
            ))
        })?;
        let X_OG = Pose::from_parts(r.pose.position.into(), rotation);
        grasps.push((X_OG, g.open_posture()));
    }
    let options = LiftOptions {
        jaw_force: a.force,
        settings: SimSettings {
            mu: a.mu,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    };
    let start = std::time::Instant::now();
    let outcomes = lift_tests(&g, &object, &grasps, &options, a.threads);
    let secs = start.elapsed().as_secs_f64();
    if let Some(path) = &a.record {
        let Some(k) = file.grasps.iter().position(|r| r.id == a.record_id) else {
            return Err(input(format!(
                "--record-id {}: no such grasp in {}",
                a.record_id,
                a.grasps.display()
            )));
        };
        let recorded = graspkit_simulation::lift_test(
            &g,
            &object,
            &grasps[k].0,
            &grasps[k].1,
            &LiftOptions {
                record_every: Some(4),
                ..options
            },
        );
        let text = serde_json::to_string(&json!({
            "format": "graspkit.trajectory/1",
            "object": object_name,
            "gripper": g.name,
            "grasp_id": a.record_id,
            "verdict": recorded.failure.map_or("held", |f| f.as_str()),
            "trajectory": recorded.trajectory,
        }))
        .map_err(|e| input(e.to_string()))?;
        graspkit_geometry::io::write_atomically(path, text.as_bytes())
            .map_err(|e| input(format!("{}: {e}", path.display())))?;
        eprintln!("wrote {}", path.display());
    }
    let held = outcomes.iter().filter(|o| o.success).count();
    if a.json {
        return print_json(&json!({
            "object": object_name,
            "gripper": g.name,
            "mass": object.mass,
            "hull_vertices": object.hull_vertices,
            "grasps": file.grasps.iter().zip(&outcomes).map(|(r, o)| json!({
                "id": r.id,
                "success": o.success,
                "failure": o.failure.map(|f| f.as_str()),
                "slip": o.slip,
                "contact_links": o.contacts_closed.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
                "squeeze": o.contacts_closed.iter().map(|(_, f)| f).sum::<f64>(),
                "simulated_seconds": o.simulated,
                "wall_seconds": o.wall,
            })).collect::<Vec<_>>(),
            "held": held,
            "seconds": secs,
        }));
    }
    println!(
        "{:>6}  {:<20} {:>8}  contact links",
        "grasp", "verdict", "slip mm"
    );
    for (r, o) in file.grasps.iter().zip(&outcomes) {
        let verdict = match o.failure {
            None => "held".to_string(),
            Some(graspkit_simulation::Failure::PenetratesAtStart { depth }) => {
                format!("penetrates {:.1} mm", depth * 1e3)
            }
            Some(f) => f.as_str().to_string(),
        };
        let links: Vec<&str> = o.contacts_closed.iter().map(|(n, _)| n.as_str()).collect();
        println!(
            "{:>6}  {:<20} {:>8.1}  {}",
            r.id,
            verdict,
            o.slip * 1e3,
            links.join(", ")
        );
    }
    eprintln!(
        "{held} of {} grasps held ({}, {:.2} kg, hull of {} vertices); {:.2} s",
        outcomes.len(),
        g.name,
        object.mass,
        object.hull_vertices,
        secs
    );
    Ok(())
}
