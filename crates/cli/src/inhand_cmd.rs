//! `graspkit inhand`: in-hand manipulation with belt fingers.

use crate::error::{CliResult, print_report};
use crate::simulate_cmd::SimObjectArgs;
use crate::values::{named, non_negative, number, positive};
use clap::{Args, Subcommand};
use graspkit::GripperRef;
use graspkit::inhand::{
    CapabilityRequest, ExecuteOptions, InHandModesRequest, InHandPlanRequest, MAX_MODE_GRASPS,
    MAX_MODE_PLANS, Primitive, PrimitiveRequest, capability, modes, plan, primitive,
};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum InhandCommand {
    /// Run a belt primitive (translate, pitch, roll) on a held object in the simulator.
    Primitive(PrimitiveArgs),
    /// Which primitives can move an object at a grasp (force and torques on it clamped).
    Capability(CapabilityArgs),
    /// Plan belt primitives from one grasp to another (RRT-Connect, quasi-static model).
    Plan(PlanArgs),
    /// An object's grasp modes: which surface each finger is on; no primitive sequence
    /// leads from one mode to another.
    Modes(ModesArgs),
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make box --size 0.05,0.05,0.05 -o cube.stl
  graspkit inhand modes --object cube.stl
  graspkit inhand modes --object bottle.stl --grasps 1000 --connect 0 --json

Grasps are sampled as the planner samples them (a surface point, a ray along its normal
to the far side, the normals within 20 deg of opposite) and grouped by the smooth patch of
the object's hull under each finger; patches split at edges bending more than 40 deg,
which the planner's model cannot roll a finger over (each belt must stay within 20 deg of
a face). A mode is written low|high: the patch under the -y finger, then the +y one.
Each mode's first grasp is planned to up to --connect others to check they connect.")]
pub struct ModesArgs {
    #[command(flatten)]
    pub held: HeldArgs,
    /// Valid grasps to sample.
    #[arg(long, default_value_t = modes_defaults().grasps as u32, value_parser = clap::value_parser!(u32).range(1..=MAX_MODE_GRASPS as i64))]
    pub grasps: u32,
    /// Plans per mode to check its grasps connect (0: none).
    #[arg(long, default_value_t = modes_defaults().connect as u32, value_parser = clap::value_parser!(u32).range(0..=MAX_MODE_PLANS as i64))]
    pub connect: u32,
    /// Budget of each plan, seconds.
    #[arg(long, default_value_t = modes_defaults().plan_time, value_parser = positive)]
    pub plan_time: f64,
    #[arg(long, default_value_t = modes_defaults().seed)]
    pub seed: u64,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit inhand plan --object ball.stl --from a.json --to b.json --json
  graspkit inhand plan --object ball.stl --from a.json --to b.json --execute --out plan.yaml --record run.glb

--from and --to are grasp pose files (JSON {position, orientation, joints}): X_OG, the
grasp frame G in the object's frame. The planner (the BOP thesis's bidirectional
RRT-Connect: antipodal samples, every primitive +-0.25, 1 and 3 steps of 5 mm or 0.2 rad
from the nearest grasp) steps a quasi-static model: the object's hull between two belt
planes, turned about the contacts' midpoint, valid while both contacts are on the belts,
each within 20 deg of a face of the object, the grasp fits the jaws and the object clears
the palm. A goal in another mode than the start (see `inhand modes`) is refused at once. Grasps in the plan are X_GO (the
object in G, centred between the jaws); it is solved when its last grasp is within 5 mm
of the goal (10 cm counts as pi rad).")]
pub struct PlanArgs {
    #[command(flatten)]
    pub held: HeldArgs,
    #[arg(long, value_name = "POSE.json")]
    pub from: PathBuf,
    #[arg(long, value_name = "POSE.json")]
    pub to: PathBuf,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Seconds.
    #[arg(long, default_value_t = 5.0, value_parser = positive)]
    pub time_limit: f64,
    /// Run the plan in physics with the closed-loop controllers (gravity along the
    /// approach) and report how far each step lands from the plan.
    #[arg(long)]
    pub execute: bool,
    /// For --execute: object mass, kg (default: from its volume at 1000 kg/m³).
    #[arg(long, value_parser = positive)]
    pub mass: Option<f64>,
    /// For --execute: friction between belts and object.
    #[arg(long, default_value_t = 0.5, value_parser = non_negative)]
    pub mu: f64,
    /// For --execute: twice one finger's contact force, newtons.
    #[arg(long, default_value_t = 20.0, value_parser = positive)]
    pub grasp_force: f64,
    /// Write the plan (and its run) as JSON or YAML.
    #[arg(long, value_name = "plan.json|plan.yaml")]
    pub out: Option<PathBuf>,
    /// For --execute: write the run in physics (JSON poses over time, or an animated .glb).
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

/// The object held between the belts and the gripper holding it.
#[derive(Args)]
pub struct HeldArgs {
    /// Object mesh (.stl, .obj, .ply), metres.
    #[arg(long)]
    pub object: PathBuf,
    #[arg(long, default_value_t = 1.0, value_parser = positive)]
    pub scale: f64,
    /// A gripper with two belts on each finger: built-in name or a .urdf file.
    #[arg(long, default_value = "bop")]
    pub gripper: String,
    /// Grasp-metadata sidecar of a URDF gripper.
    #[arg(long)]
    pub sidecar: Option<PathBuf>,
}

impl HeldArgs {
    fn gripper(&self) -> GripperRef {
        GripperRef {
            name: self.gripper.clone(),
            sidecar: self.sidecar.clone(),
        }
    }
}

/// `inhand modes`' defaults, the library's.
fn modes_defaults() -> InHandModesRequest {
    InHandModesRequest::new("")
}

#[derive(Args)]
#[command(after_help = "Example:
  graspkit inhand capability --object bottle.stl --mass 0.3 --mu 0.23 --grasp-force 40

The hand holds the object at --pose (default: G at the mesh's origin and axes), the object
is clamped there, and each primitive runs both ways: the force along z (translate) or the
torque about x (pitch) or y (roll) the belts exert, sliding at --mu, is what it can
deliver. It moves the object when that exceeds the worst case of the weight: m g, or m g d
with d the centre of mass's distance from the axis through the contacts' midpoint.")]
pub struct CapabilityArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    #[arg(long, default_value = "bop")]
    pub gripper: String,
    #[arg(long, value_name = "POSE.json")]
    pub pose: Option<PathBuf>,
    /// Twice one finger's contact force, newtons.
    #[arg(long, default_value_t = 40.0, value_parser = positive)]
    pub grasp_force: f64,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
#[command(after_help = "Examples:
  graspkit mesh make sphere --radius 0.025 -o ball.stl
  graspkit inhand primitive --object ball.stl --primitive pitch --amount 3.14159
  graspkit inhand primitive --object ball.stl --primitive translate --amount 0.02 --open-loop --trials 5

The hand (default bop: two belts per finger) closes on the object with --grasp-force
(twice one finger's contact force, as the BOP thesis defines it) at the grasp --pose
(default: G at the mesh's origin and axes), gravity along the approach (fingers down).
Primitives in G (+z approach, +y closing): translate along z (metres; all belts the same
way), pitch about x (radians; one finger's belts against the other's), roll about y
(radians; each finger's two belts against each other). Closed loop (default): proportional
control on the object's pose until the errors are under 1 mm and 0.03 rad or a timeout
(1 s plus three times the time at full belt speed, at most 12 s).
--open-loop: each belt runs the travel the start geometry predicts. Reported per trial:
the change reached and the error from the expected grasp (10 cm counts as pi rad).")]
pub struct PrimitiveArgs {
    #[command(flatten)]
    pub target: SimObjectArgs,
    /// A gripper with two belts on each finger: built-in name or a .urdf file.
    #[arg(long, default_value = "bop")]
    pub gripper: String,
    /// The grasp X_OG: a pose file (JSON {position, orientation, joints}).
    #[arg(long, value_name = "POSE.json")]
    pub pose: Option<PathBuf>,
    /// Which primitive: translate along z, pitch about x, roll about y (of G).
    #[arg(long, value_parser = named(&Primitive::ALL))]
    pub primitive: Primitive,
    /// Metres (translate) or radians (pitch, roll), signed.
    #[arg(long, value_parser = number, allow_hyphen_values = true)]
    pub amount: f64,
    /// Run the belts' predicted travel without pose feedback.
    #[arg(long)]
    pub open_loop: bool,
    /// Twice one finger's contact force, newtons.
    #[arg(long, default_value_t = 20.0, value_parser = positive)]
    pub grasp_force: f64,
    /// Runs, each from its own seeded placement (see --perturb-mm, --perturb-deg).
    #[arg(long, default_value_t = 1)]
    pub trials: usize,
    /// Seed of the placement perturbations.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Per-trial placement error: uniform within ± this many millimetres along x and z...
    #[arg(long, default_value_t = 0.0, value_parser = non_negative)]
    pub perturb_mm: f64,
    /// ...and ± this many degrees about a random axis.
    #[arg(long, default_value_t = 0.0, value_parser = non_negative)]
    pub perturb_deg: f64,
    /// No gravity.
    #[arg(long)]
    pub no_gravity: bool,
    /// Write trial 0's run (object and link poses over time as JSON, or an animated .glb
    /// to play in a viewer).
    #[arg(long, value_name = "out.json|out.glb")]
    pub record: Option<PathBuf>,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(cmd: InhandCommand) -> CliResult {
    match cmd {
        InhandCommand::Primitive(a) => run_primitive(a),
        InhandCommand::Capability(a) => run_capability(a),
        InhandCommand::Plan(a) => run_plan(a),
        InhandCommand::Modes(a) => {
            let r = modes(&InHandModesRequest {
                gripper: a.held.gripper(),
                object: a.held.object,
                scale: a.held.scale,
                grasps: a.grasps as usize,
                connect: a.connect as usize,
                plan_time: a.plan_time,
                seed: a.seed,
            })?;
            print_report(a.json, &r)
        }
    }
}

fn run_plan(a: PlanArgs) -> CliResult {
    let r = plan(&InHandPlanRequest {
        gripper: a.held.gripper(),
        object: a.held.object,
        scale: a.held.scale,
        from: a.from.into(),
        to: a.to.into(),
        seed: a.seed,
        time_limit: a.time_limit,
        execute: a.execute.then_some(ExecuteOptions {
            mass: a.mass,
            mu: a.mu,
            grasp_force: a.grasp_force,
        }),
        out: a.out,
        record: a.record,
    })?;
    for p in &r.written {
        eprintln!("wrote {}", p.display());
    }
    print_report(a.json, &r)
}

fn run_capability(a: CapabilityArgs) -> CliResult {
    let r = capability(&CapabilityRequest {
        target: a.target.spec(),
        gripper: a.target.gripper(&a.gripper),
        pose: a.pose.map(Into::into),
        grasp_force: a.grasp_force,
    })?;
    print_report(a.json, &r)
}

fn run_primitive(a: PrimitiveArgs) -> CliResult {
    let r = primitive(&PrimitiveRequest {
        target: a.target.spec(),
        gripper: a.target.gripper(&a.gripper),
        pose: a.pose.map(Into::into),
        primitive: a.primitive,
        amount: a.amount,
        closed_loop: !a.open_loop,
        grasp_force: a.grasp_force,
        trials: a.trials,
        seed: a.seed,
        perturb_position: a.perturb_mm * 1e-3,
        perturb_angle: a.perturb_deg.to_radians(),
        gravity: !a.no_gravity,
        record: a.record,
    })?;
    print_report(a.json, &r)
}
