//! `graspkit inhand primitive`: run a belt primitive (BOP, thesis chapter 3) on a held
//! object in the simulator, open or closed loop, over perturbed placements;
//! `graspkit inhand capability`: which primitives can move an object at a grasp.

use crate::error::{Error, Result};
use crate::grasp::GraspPoseSource;
use crate::gripper::{GripperRef, resolve_gripper};
use crate::mesh::load_mesh;
use crate::simulate::{SimObjectSpec, TrajectoryFile, check_record, sim_body};
use graspkit_geometry::Mesh;
use graspkit_gripper::Gripper;
use graspkit_inhand::control::{ControlSettings, LoopKind};
pub use graspkit_inhand::limits::PrimitiveCapability;
pub use graspkit_inhand::{Change, Primitive};
use graspkit_inhand::{TrialSpec, run_trial};
use graspkit_simulation::SimSettings;
use graspkit_spatial::{Pose, PoseJson};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::{self, Display};
use std::path::PathBuf;

/// Most trials one request runs.
pub const MAX_TRIALS: usize = 1000;

mod modes;
mod plan;
pub use modes::{
    InHandModesReport, InHandModesRequest, MAX_MODE_GRASPS, MAX_MODE_PLANS, modes, modes_on,
};
pub use plan::{ExecuteOptions, InHandPlanReport, InHandPlanRequest, plan, plan_on};

/// `graspkit inhand primitive`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PrimitiveRequest {
    pub target: SimObjectSpec,
    /// A gripper with belts on both fingers (`bop`).
    pub gripper: GripperRef,
    /// The grasp `X_OG` (a pose file or the pose); None: G at the mesh frame's origin and
    /// axes.
    pub pose: Option<GraspPoseSource>,
    pub primitive: Primitive,
    /// Metres for translate, radians for pitch and roll.
    pub amount: f64,
    pub closed_loop: bool,
    /// Twice one finger's contact force, N (the thesis's definition).
    pub grasp_force: f64,
    pub trials: usize,
    pub seed: u64,
    /// Placement perturbation per trial: ± metres along x and z of G, ± radians.
    pub perturb_position: f64,
    pub perturb_angle: f64,
    /// Gravity along the approach (fingers down); off: no gravity.
    pub gravity: bool,
    /// Write trial 0's run (closing, settling, the primitive): JSON poses over time, or an
    /// animated `.glb`.
    pub record: Option<PathBuf>,
}

impl PrimitiveRequest {
    /// `graspkit inhand primitive`'s defaults for `object`: the `bop` gripper at the mesh's
    /// origin and axes, closed loop, 20 N, one trial without perturbation, gravity on.
    pub fn new(object: impl Into<PathBuf>, primitive: Primitive, amount: f64) -> PrimitiveRequest {
        PrimitiveRequest {
            target: SimObjectSpec::new(object),
            gripper: GripperRef::named("bop"),
            pose: None,
            primitive,
            amount,
            closed_loop: true,
            grasp_force: 20.0,
            trials: 1,
            seed: 0,
            perturb_position: 0.0,
            perturb_angle: 0.0,
            gravity: true,
            record: None,
        }
    }
}

/// One trial's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrimitiveTrial {
    /// Closed loop: every error under its threshold in time; open loop: every belt ran
    /// its travel.
    pub finished: bool,
    /// Seconds the belts ran.
    pub duration: f64,
    /// The true change (metres, radians).
    pub change: Change,
    /// Distance of the end grasp from the expected one, metres (10 cm ≡ π rad).
    pub error: f64,
    /// Both fingers still touch the object.
    pub held: bool,
    pub X_GO_start: PoseJson,
    pub X_GO_end: PoseJson,
}

/// What the primitive did over the trials.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrimitiveReport {
    pub primitive: Primitive,
    pub mode: LoopKind,
    pub amount: f64,
    pub grasp_force: f64,
    pub trials: Vec<PrimitiveTrial>,
    /// Trials that finished and still held.
    pub finished: usize,
    pub mean_error: f64,
    pub max_error: f64,
}

fn check(req: &PrimitiveRequest) -> Result<()> {
    let limit = if req.primitive == Primitive::Translate {
        1.0
    } else {
        100.0
    };
    if !(req.amount.is_finite() && req.amount.abs() <= limit) {
        return Err(Error::bad_input(format!(
            "amount must be finite and within ±{limit} {}, got {:e}",
            req.primitive.unit_name(),
            req.amount
        )));
    }
    check_grasp_force(req.grasp_force)?;
    if req.trials == 0 || req.trials > MAX_TRIALS {
        return Err(Error::bad_input(format!(
            "trials must be 1..={MAX_TRIALS}, got {}",
            req.trials
        )));
    }
    let ok = |v: f64, max: f64| v.is_finite() && (0.0..=max).contains(&v);
    if !ok(req.perturb_position, 0.05) || !ok(req.perturb_angle, 1.0) {
        return Err(Error::bad_input(
            "perturbation must be 0-0.05 m and 0-1 rad",
        ));
    }
    Ok(())
}

/// The gripper, which must carry belts on at least two fingers.
pub(crate) fn belted_gripper(r: &GripperRef) -> Result<Gripper> {
    let g = resolve_gripper(r)?;
    let links: std::collections::BTreeSet<usize> =
        g.active_surfaces().iter().map(|a| a.link).collect();
    if g.active_surfaces().len() < 3 || links.len() < 2 {
        return Err(Error::bad_input(format!(
            "{} has {} belts on {} links; primitives need two belts on each of two fingers (e.g. bop)",
            g.name(),
            g.active_surfaces().len(),
            links.len()
        )));
    }
    Ok(g)
}

/// `X_OG` from a pose file or the given pose, or G at the mesh frame.
fn grasp_of(pose: Option<&GraspPoseSource>, g: &Gripper) -> Result<Pose> {
    Ok(match pose {
        Some(p) => p.resolve("pose", g)?.0,
        None => Pose::IDENTITY,
    })
}

/// `graspkit inhand primitive`. Trials run in parallel; each has its own world and
/// placement seed, so the report does not depend on the thread count.
pub fn primitive(req: &PrimitiveRequest) -> Result<PrimitiveReport> {
    check(req)?;
    primitive_on(req, &load_mesh(&req.target.object, req.target.scale)?)
}

/// [`primitive`] on `mesh` (already at `req.target.scale`; `req.target.object` only names
/// it in errors and recordings).
pub fn primitive_on(req: &PrimitiveRequest, mesh: &Mesh) -> Result<PrimitiveReport> {
    check(req)?;
    check_record(req.record.as_deref())?;
    let g = belted_gripper(&req.gripper)?;
    let object = sim_body(&req.target, mesh)?;
    let X_OG = grasp_of(req.pose.as_ref(), &g)?;
    let mode = if req.closed_loop {
        LoopKind::Closed
    } else {
        LoopKind::Open
    };
    let spec = TrialSpec {
        primitive: req.primitive,
        amount: req.amount,
        mode,
        grasp_force: req.grasp_force,
        gravity: req.gravity,
        perturb_position: req.perturb_position,
        perturb_angle: req.perturb_angle,
        seed: req.seed,
        control: ControlSettings::default(),
    };
    let settings = SimSettings {
        mu: req.target.mu,
        ..SimSettings::default()
    };
    let record_every = req.record.as_ref().map(|_| 4);
    let runs: Vec<_> = (0..req.trials as u64)
        .into_par_iter()
        .map(|k| {
            let every = if k == 0 { record_every } else { None };
            run_trial(&g, &object, &X_OG, &spec, k, &settings, every)
        })
        .collect();
    if let (Some(path), Some((_, trajectory))) = (&req.record, runs.first()) {
        TrajectoryFile::run(&req.target, &g, trajectory.clone()).write(path, &g, mesh)?;
    }
    let trials: Vec<PrimitiveTrial> = runs
        .into_iter()
        .map(|(r, _)| PrimitiveTrial {
            finished: r.finished,
            duration: r.duration,
            change: r.change,
            error: r.error,
            held: r.held,
            X_GO_start: (&r.X_GO_start).into(),
            X_GO_end: (&r.X_GO_end).into(),
        })
        .collect();
    let n = trials.len() as f64;
    Ok(PrimitiveReport {
        primitive: req.primitive,
        mode,
        amount: req.amount,
        grasp_force: req.grasp_force,
        finished: trials.iter().filter(|t| t.finished && t.held).count(),
        mean_error: trials.iter().map(|t| t.error).sum::<f64>() / n,
        max_error: trials.iter().map(|t| t.error).fold(0.0, f64::max),
        trials,
    })
}

impl Display for PrimitiveReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mode = match self.mode {
            LoopKind::Open => "open loop",
            LoopKind::Closed => "closed loop",
        };
        writeln!(
            f,
            "{} by {} {}, {mode}, grasp force {} N",
            self.primitive.as_str(),
            self.amount,
            self.primitive.unit_name(),
            self.grasp_force
        )?;
        writeln!(
            f,
            "trial  finished  held  seconds    z mm  pitch rad  roll rad  error mm"
        )?;
        for (k, t) in self.trials.iter().enumerate() {
            writeln!(
                f,
                "{k:>5}  {:>8}  {:>4}  {:>7.2}  {:>6.2}  {:>9.3}  {:>8.3}  {:>8.2}",
                if t.finished { "yes" } else { "no" },
                if t.held { "yes" } else { "no" },
                t.duration,
                t.change.z * 1e3,
                t.change.pitch,
                t.change.roll,
                t.error * 1e3
            )?;
        }
        writeln!(
            f,
            "{} of {} finished holding; error mean {:.2} mm, max {:.2} mm (10 cm ≡ π rad)",
            self.finished,
            self.trials.len(),
            self.mean_error * 1e3,
            self.max_error * 1e3
        )
    }
}

/// `graspkit inhand capability`: which primitives can move this object at this grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CapabilityRequest {
    pub target: SimObjectSpec,
    pub gripper: GripperRef,
    /// The grasp `X_OG`; None: G at the mesh frame.
    pub pose: Option<GraspPoseSource>,
    /// Twice one finger's contact force, N.
    pub grasp_force: f64,
}

impl CapabilityRequest {
    /// `graspkit inhand capability`'s defaults for `object`: `bop` at the mesh's origin and
    /// axes, 40 N.
    pub fn new(object: impl Into<PathBuf>) -> CapabilityRequest {
        CapabilityRequest {
            target: SimObjectSpec::new(object),
            gripper: GripperRef::named("bop"),
            pose: None,
            grasp_force: 40.0,
        }
    }
}

/// The primitives' force and torques at this grasp against the object's weight.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CapabilityReport {
    /// kg.
    pub mass: f64,
    pub mu: f64,
    pub grasp_force: f64,
    pub primitives: Vec<PrimitiveCapability>,
}

/// `graspkit inhand capability`.
pub fn capability(req: &CapabilityRequest) -> Result<CapabilityReport> {
    check_grasp_force(req.grasp_force)?;
    capability_on(req, &load_mesh(&req.target.object, req.target.scale)?)
}

/// [`capability`] on `mesh` (already at `req.target.scale`).
pub fn capability_on(req: &CapabilityRequest, mesh: &Mesh) -> Result<CapabilityReport> {
    check_grasp_force(req.grasp_force)?;
    let g = belted_gripper(&req.gripper)?;
    let object = sim_body(&req.target, mesh)?;
    let X_OG = grasp_of(req.pose.as_ref(), &g)?;
    let settings = SimSettings {
        mu: req.target.mu,
        ..SimSettings::default()
    };
    Ok(CapabilityReport {
        mass: object.mass,
        mu: req.target.mu,
        grasp_force: req.grasp_force,
        primitives: graspkit_inhand::limits::capability(
            &g,
            &object,
            &X_OG,
            req.grasp_force,
            &settings,
        ),
    })
}

impl Display for CapabilityReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:.3} kg, mu {}, grasp force {} N (clamped readings at this grasp)",
            self.mass, self.mu, self.grasp_force
        )?;
        writeln!(
            f,
            "primitive  available  required  unit  lever mm  moves it"
        )?;
        for c in &self.primitives {
            let unit = if c.primitive == Primitive::Translate {
                "N"
            } else {
                "N·m"
            };
            writeln!(
                f,
                "{:<9}  {:>9.4}  {:>8.4}  {unit:<4}  {:>8.2}  {}",
                c.primitive.as_str(),
                c.available,
                c.required,
                c.lever * 1e3,
                if c.feasible { "yes" } else { "no" }
            )?;
        }
        Ok(())
    }
}
pub(crate) fn check_grasp_force(f: f64) -> Result<()> {
    if f.is_finite() && f > 0.0 && f <= 1000.0 {
        Ok(())
    } else {
        Err(Error::bad_input(format!(
            "grasp force must be in (0, 1000] N, got {f:e}"
        )))
    }
}
