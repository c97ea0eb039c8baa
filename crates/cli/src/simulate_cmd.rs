//! `graspkit simulate lift|pull-in`: physics validation of grasps.

use crate::error::{CliResult, emit, print_json, print_report, warn_all};
use crate::values::{named, non_negative, number, positive, threads};
use clap::{Args, Subcommand};
use graspkit::simulate::{CollisionKind, LiftRequest, PullInRequest, SimObjectSpec, lift, pull_in};
use graspkit::{ClosingMode, GripperRef};
use std::path::PathBuf;

/// The object and its physics, shared by the simulate commands.
#[derive(Args)]
pub struct SimObjectArgs {
    /// Object mesh (.stl, .obj, .ply), metres.
    #[arg(long)]
    pub object: PathBuf,
    /// Friction coefficient between hand and object.
    #[arg(long, default_value_t = 0.8, value_parser = non_negative)]
    pub mu: f64,
    /// Object mass, kg (default: from its volume at --density).
    #[arg(long, value_parser = positive)]
    pub mass: Option<f64>,
    /// kg/m³, used when --mass is not given.
    #[arg(long, default_value_t = 1000.0, value_parser = positive)]
    pub density: f64,
    /// Multiply the object's coordinates by S first.
    #[arg(long, default_value_t = 1.0, value_parser = positive)]
    pub scale: f64,
    /// The object's collision shape: its convex hull, a V-HACD convex decomposition (cached
    /// under ~/.cache/graspkit/vhacd), or auto: the hull, and the decomposition for the
    /// grasps whose open hand reaches into a concavity the hull fills (a mug's inside).
    #[arg(long, value_parser = named(&CollisionKind::ALL), default_value = "auto")]
    pub collision: CollisionKind,
    /// Grasp-metadata sidecar of a URDF gripper (default: the URDF path with .yaml).
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
}

impl SimObjectArgs {
    pub(crate) fn spec(&self) -> SimObjectSpec {
        SimObjectSpec {
            object: self.object.clone(),
            scale: self.scale,
            mu: self.mu,
            mass: self.mass,
            density: self.density,
            collision: self.collision,
        }
    }

    pub(crate) fn gripper(&self, name: &str) -> GripperRef {
        GripperRef {
            name: name.to_string(),
            sidecar: self.sidecar.clone(),
        }
    }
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
    /// The fingertip grasp: X_OG and joints (JSON, see below).
    #[arg(long, value_name = "POSE.json")]
    pub pose: PathBuf,
    /// Belt surface speed, m/s.
    #[arg(long, default_value_t = 0.05, value_parser = number)]
    pub belt_speed: f64,
    /// Seconds the belts run.
    #[arg(long, default_value_t = 2.0, value_parser = positive)]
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
penetrates at start (the open hand overlaps the object's collision shape by > 1 mm),
closed on nothing, slipped, dropped. Collision uses the object's convex hull simplified to
400 support points, and with --collision auto its V-HACD decomposition for the grasps
whose open hand overlaps the hull (the JSON's collision_parts says which). 'push mm'
(closing_shift) is how far the object moved while the jaws closed. The verdicts are the
same with any --threads.")]
pub struct LiftArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    /// Built-in gripper name or a .urdf file.
    #[arg(long)]
    pub gripper: String,
    /// Grasp file (graspkit.grasps/1) of this object and gripper.
    #[arg(long)]
    pub grasps: PathBuf,
    /// Squeeze per jaw of a parallel-jaw gripper, newtons.
    #[arg(long, default_value_t = 40.0, value_parser = positive)]
    pub force: f64,
    /// Worker threads (default: all cores); the verdicts do not depend on it.
    #[arg(long, value_parser = threads)]
    pub threads: Option<usize>,
    /// Write the run of grasp --record-id: object and link poses over time as JSON, or
    /// as an animated binary glTF (.glb) to play in a viewer.
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    /// The grasp id whose run --record writes.
    #[arg(long, default_value_t = 0)]
    pub record_id: u64,
    /// How the hand closes: free (the object floats, gravity off) or on_support (it stands
    /// on a table under gravity, a pick from a surface) [default: the gripper's
    /// closing_mode, free unless its sidecar says otherwise].
    #[arg(long, value_parser = named(&ClosingMode::ALL))]
    pub closing_mode: Option<ClosingMode>,
    /// Store each grasp's verdict in this database (--grasps must be exported from it:
    /// graspkit db export); all or nothing.
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// Print the verdicts as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: SimulateCommand) -> CliResult {
    match cmd {
        SimulateCommand::Lift(a) => run_lift(a),
        SimulateCommand::PullIn(a) => run_pull_in(a),
    }
}

fn run_pull_in(a: PullInArgs) -> CliResult {
    let r = pull_in(&PullInRequest {
        target: a.target.spec(),
        gripper: a.target.gripper(&a.gripper),
        pose: a.pose.into(),
        belt_speed: a.belt_speed,
        duration: a.duration,
        record: a.record,
    })?;
    if let Some(p) = &r.recorded {
        eprintln!("wrote {}", p.display());
    }
    print_report(a.json, &r)
}

fn run_lift(a: LiftArgs) -> CliResult {
    let r = lift(&LiftRequest {
        target: a.target.spec(),
        gripper: a.target.gripper(&a.gripper),
        grasps: a.grasps,
        force: a.force,
        record: a.record,
        record_id: a.record_id,
        closing_mode: a.closing_mode,
        db: a.db,
    })?;
    warn_all(&r.warnings);
    if let Some(p) = &r.recorded {
        eprintln!("wrote {}", p.display());
    }
    if a.json {
        return print_json(&r);
    }
    emit(&r.to_string())?;
    eprintln!(
        "{} of {} grasps held ({}, {:.2} kg, hull of {} vertices); {:.2} s",
        r.held,
        r.grasps.len(),
        r.gripper,
        r.mass,
        r.hull_vertices,
        r.seconds
    );
    Ok(())
}
