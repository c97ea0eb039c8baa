//! `graspkit simulate lift`: physics validation of stored grasps.

use crate::error::{CliResult, input, print_json};
use clap::{Args, Subcommand};
use graspkit_grasp_file::GraspFile;
use graspkit_simulation::object::{CollisionModel, DEFAULT_HULL_DIRECTIONS};
use graspkit_simulation::{LiftOptions, SimObject, SimSettings, lift_tests};
use parry3d_f64::math::Pose;
use serde_json::json;
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum CollisionArg {
    Hull,
    Decomposition,
}

/// The object and its physics, shared by the simulate commands.
#[derive(Args)]
pub struct SimObjectArgs {
    /// Object mesh (.stl, .obj, .ply), metres.
    #[arg(long)]
    pub object: PathBuf,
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
    /// The object's collision shape: its convex hull, or a V-HACD convex decomposition
    /// (for concave objects such as mugs; cached under ~/.cache/graspkit/vhacd).
    #[arg(long, value_enum, default_value = "hull")]
    pub collision: CollisionArg,
}

#[derive(Subcommand)]
pub enum SimulateCommand {
    /// Lift test: close with bounded effort, lift 10 cm in 1 s, shake 2 s, hold 0.5 s.
    Lift(LiftArgs),
    /// Belt pull-in from a fingertip grasp (grippers with belts, e.g. velvet).
    PullIn(PullInArgs),
}

#[derive(Args)]
#[command(after_help = "Example:
  graspkit simulate pull-in --object can.stl --gripper velvet --pose pinch.json

The pose file is JSON {position: {x, y, z}, orientation: {x, y, z, w}, joints: {...}}: the
grasp frame G in the object's frame, joints not named start open. Gravity is off. The hand
closes and squeezes; then the belts run (--belt-speed, --duration) while the fingers keep
squeezing. Reported: the links touching before and after, how far the object moved toward
the palm, and the pull-out force (a pull away from the palm ramped at 20 N/s until the
object moves 5 mm in the hand) before and after.")]
pub struct PullInArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    /// A gripper with belts (active surfaces): built-in name or a .urdf file.
    #[arg(long, default_value = "velvet")]
    pub gripper: String,
    /// Grasp-metadata sidecar of a URDF gripper (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    /// The fingertip grasp: X_OG and joints (JSON, see below).
    #[arg(long, value_name = "POSE.json")]
    pub pose: PathBuf,
    /// Belt surface speed, m/s.
    #[arg(long, default_value_t = 0.05)]
    pub belt_speed: f64,
    /// Seconds the belts run.
    #[arg(long, default_value_t = 2.0)]
    pub duration: f64,
    /// Write the pull-in run (JSON poses over time, or an animated .glb).
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit plan --object ball.stl --gripper robotiq-2f85 --out grasps.yaml
  graspkit simulate lift --object ball.stl --gripper robotiq-2f85 --grasps grasps.yaml
  graspkit simulate lift ... --json --record lift0.json --record-id 0

Each grasp starts with the open hand at its X_OG (gravity along -z of the object's mesh
frame, the object at rest). Parallel jaws squeeze with --force newtons each, other joints
with their effort limits. Verdicts: held (slip < 20 mm relative to the fingers),
penetrates at start (the open hand overlaps the object's hull by > 1 mm), closed on
nothing, slipped, dropped. Collision uses the object's convex hull simplified to 400
support points (concave parts are filled). The verdicts are the same with any --threads.")]
pub struct LiftArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    /// Built-in gripper name or a .urdf file.
    #[arg(long)]
    pub gripper: String,
    /// Grasp-metadata sidecar of a URDF gripper (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
    /// Grasp file (graspkit.grasps/1) of this object and gripper.
    #[arg(long)]
    pub grasps: PathBuf,
    /// Squeeze per jaw of a parallel-jaw gripper, newtons.
    #[arg(long, default_value_t = 40.0)]
    pub force: f64,
    /// Worker threads (default: all cores); the verdicts do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the run of grasp --record-id: object and link poses over time as JSON, or
    /// as an animated binary glTF (.glb) to play in a viewer.
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    /// The grasp id whose run --record writes.
    #[arg(long, default_value_t = 0)]
    pub record_id: u64,
    /// Print the verdicts as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: SimulateCommand) -> CliResult {
    match cmd {
        SimulateCommand::Lift(a) => lift(a),
        SimulateCommand::PullIn(a) => pull_in(a),
    }
}

/// The object for the simulator, or an error naming its file.
fn sim_object(t: &SimObjectArgs) -> CliResult<(graspkit_geometry::Mesh, SimObject)> {
    let (path, scale, mass, density) = (&t.object, t.scale, t.mass, t.density);
    let mut mesh = graspkit_geometry::load_mesh(path)?;
    if scale != 1.0 {
        mesh = mesh.scaled(scale);
    }
    let model = match t.collision {
        CollisionArg::Hull => CollisionModel::Hull,
        CollisionArg::Decomposition => CollisionModel::Decomposition,
    };
    let cache = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .map(|c| c.join("graspkit").join("vhacd"));
    let object = SimObject::with_collision(
        &mesh,
        mass,
        density,
        DEFAULT_HULL_DIRECTIONS,
        model,
        cache.as_deref(),
    )
    .map_err(|e| input(format!("{}: {e}", path.display())))?;
    Ok((mesh, object))
}

fn is_glb(p: &std::path::Path) -> bool {
    p.extension().is_some_and(|e| e.eq_ignore_ascii_case("glb"))
}

/// Refuses a --record path that is neither .json nor .glb.
fn check_record(record: &Option<PathBuf>) -> CliResult {
    if let Some(p) = record
        && !(is_glb(p)
            || p.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("json")))
    {
        return Err(input(format!(
            "--record {}: trajectories are written as .json or .glb",
            p.display()
        )));
    }
    Ok(())
}

/// Writes a recorded run atomically: an animated binary glTF for `.glb`, else the
/// `graspkit.trajectory/1` JSON `value` (whose `trajectory` is `trajectory`).
fn write_trajectory(
    path: &std::path::Path,
    value: serde_json::Value,
    trajectory: Option<&graspkit_simulation::record::Trajectory>,
    gripper: &graspkit_gripper::Gripper,
    mesh: &graspkit_geometry::Mesh,
) -> CliResult {
    let bytes = if is_glb(path) {
        trajectory
            .map(|t| t.to_glb(gripper, mesh))
            .unwrap_or_default()
    } else {
        serde_json::to_vec(&value).map_err(|e| input(e.to_string()))?
    };
    graspkit_geometry::io::write_atomically(path, &bytes)
        .map_err(|e| input(format!("{}: {e}", path.display())))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

fn pull_in(a: PullInArgs) -> CliResult {
    let ok = [a.belt_speed, a.duration, a.target.scale]
        .iter()
        .all(|v| v.is_finite())
        && a.duration > 0.0
        && a.target.scale > 0.0
        && a.target.mu.is_finite()
        && a.target.mu >= 0.0;
    if !ok {
        return Err(input(
            "--duration and --scale must be > 0, --belt-speed finite and --mu >= 0",
        ));
    }
    check_record(&a.record)?;
    let (mesh, object) = sim_object(&a.target)?;
    let g = crate::gripper_cmd::find(&a.gripper, a.sidecar.as_ref())?;
    let (X_OG, q0) = crate::gripper_cmd::read_pose_file(&a.pose, &g)?;
    let options = graspkit_simulation::PullInOptions {
        belt_speed: a.belt_speed,
        duration: a.duration,
        settings: SimSettings {
            mu: a.target.mu,
            ..SimSettings::default()
        },
        record_every: a.record.as_ref().map(|_| 4),
        ..Default::default()
    };
    let r = graspkit_simulation::pull_in(&g, &object, &X_OG, &q0, &options)
        .map_err(|e| input(format!("{}: {e}", a.pose.display())))?;
    if let Some(path) = &a.record {
        write_trajectory(
            path,
            json!({
                "format": "graspkit.trajectory/1",
                "object": a.target.object.display().to_string(),
                "gripper": g.name,
                "trajectory": r.trajectory,
            }),
            r.trajectory.as_ref(),
            &g,
            &mesh,
        )?;
    }
    let links = |c: &[(String, f64)]| c.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    let limit = options.pull_max;
    if a.json {
        return print_json(&json!({
            "contacts_before": links(&r.contacts_before),
            "contacts_after": links(&r.contacts_after),
            "travel": r.travel,
            "pull_out_before": r.pull_out_before,
            "pull_out_after": r.pull_out_after,
            "pull_out_limit": limit,
            "q_before": r.q_before,
            "q_after": r.q_after,
        }));
    }
    let force = |f: f64| {
        if f >= limit {
            format!(">= {limit:.0} N (never let go)")
        } else {
            format!("{f:.1} N")
        }
    };
    println!("before: {}", links(&r.contacts_before).join(", "));
    println!("after:  {}", links(&r.contacts_after).join(", "));
    println!("moved toward the palm: {:.1} mm", r.travel * 1e3);
    println!(
        "pull-out force: {} before, {} after",
        force(r.pull_out_before),
        force(r.pull_out_after)
    );
    Ok(())
}

fn lift(a: LiftArgs) -> CliResult {
    let ok = a.force.is_finite()
        && a.force > 0.0
        && a.target.mu.is_finite()
        && a.target.mu >= 0.0
        && a.target.scale.is_finite()
        && a.target.scale > 0.0;
    if !ok {
        return Err(input("--force and --scale must be > 0 and --mu >= 0"));
    }
    if a.threads == Some(0) {
        return Err(input("--threads must be at least 1"));
    }
    check_record(&a.record)?;
    let object_name = a.target.object.display().to_string();
    let (mesh, object) = sim_object(&a.target)?;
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
            mu: a.target.mu,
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
        write_trajectory(
            path,
            json!({
                "format": "graspkit.trajectory/1",
                "object": object_name,
                "gripper": g.name,
                "grasp_id": a.record_id,
                "verdict": recorded.failure.map_or("held", |f| f.as_str()),
                "trajectory": recorded.trajectory,
            }),
            recorded.trajectory.as_ref(),
            &g,
            &mesh,
        )?;
    }
    let held = outcomes.iter().filter(|o| o.success).count();
    if a.json {
        return print_json(&json!({
            "object": object_name,
            "gripper": g.name,
            "mass": object.mass,
            "hull_vertices": object.hull_vertices,
            "collision_parts": object.parts,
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
