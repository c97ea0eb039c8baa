//! `graspkit inhand plan`: a grasp-to-grasp plan of belt primitives (BOP, thesis §3.1.4),
//! optionally run in physics, written to a file and recorded.

use super::{belted_gripper, check_grasp_force};
use crate::error::{Error, Result, write_file};
use crate::grasp::GraspPoseSource;
use crate::gripper::GripperRef;
use crate::mesh::load_mesh;
use crate::simulate::{SimObjectSpec, TrajectoryFile, check_record, sim_body};
use graspkit_geometry::Mesh;
use graspkit_simulation::SimSettings;
use serde::{Deserialize, Serialize};
use std::fmt::{self, Display};
use std::path::{Path, PathBuf};

/// `graspkit inhand plan`: a grasp-to-grasp plan of belt primitives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InHandPlanRequest {
    /// The object mesh and its scale.
    pub object: PathBuf,
    pub scale: f64,
    pub gripper: GripperRef,
    /// The start and the goal `X_OG`: grasp pose files or the poses.
    pub from: GraspPoseSource,
    pub to: GraspPoseSource,
    pub seed: u64,
    /// Wall-clock budget, seconds.
    pub time_limit: f64,
    /// Run the plan in physics too.
    pub execute: Option<ExecuteOptions>,
    /// Write the report (the plan and its run) here: `.json`, or YAML (`.yaml`, `.yml`).
    pub out: Option<PathBuf>,
    /// Write the physics run (needs `execute`): JSON poses over time, or an animated `.glb`.
    pub record: Option<PathBuf>,
}

impl InHandPlanRequest {
    /// `graspkit inhand plan`'s defaults: `bop`, seed 0, 5 s, not executed.
    pub fn new(
        object: impl Into<PathBuf>,
        from: GraspPoseSource,
        to: GraspPoseSource,
    ) -> InHandPlanRequest {
        InHandPlanRequest {
            object: object.into(),
            scale: 1.0,
            gripper: GripperRef::named("bop"),
            from,
            to,
            seed: 0,
            time_limit: 5.0,
            execute: None,
            out: None,
            record: None,
        }
    }
}

impl Default for ExecuteOptions {
    /// `graspkit inhand plan --execute`'s defaults: mass from the volume, μ 0.5, 20 N.
    fn default() -> ExecuteOptions {
        ExecuteOptions {
            mass: None,
            mu: 0.5,
            grasp_force: 20.0,
        }
    }
}

/// How a plan runs in physics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExecuteOptions {
    /// kg (None: from the mesh's volume at 1000 kg/m³).
    pub mass: Option<f64>,
    pub mu: f64,
    /// Twice one finger's contact force, N.
    pub grasp_force: f64,
}

/// The plan, and its run in physics when asked.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InHandPlanReport {
    pub plan: graspkit_inhand::plan::InHandPlan,
    pub execution: Option<graspkit_inhand::execute::Execution>,
    /// The files written (`out`, `record`).
    #[serde(skip)]
    pub written: Vec<PathBuf>,
}

/// `graspkit inhand plan`. The plan's grasps are `X_GO` (the object in the hand frame G,
/// centred between the jaws).
pub fn plan(req: &InHandPlanRequest) -> Result<InHandPlanReport> {
    check_time_limit(req.time_limit)?;
    plan_on(req, &load_mesh(&req.object, req.scale)?)
}

fn check_time_limit(t: f64) -> Result<()> {
    if t.is_finite() && t > 0.0 && t <= 3600.0 {
        Ok(())
    } else {
        Err(Error::bad_input(format!(
            "time limit must be in (0, 3600] seconds, got {t:e}"
        )))
    }
}

/// [`plan`] on `mesh` (already at `req.scale`; `req.object` names it in errors).
pub fn plan_on(req: &InHandPlanRequest, mesh: &Mesh) -> Result<InHandPlanReport> {
    check_time_limit(req.time_limit)?;
    check_outputs(req)?;
    let g = belted_gripper(&req.gripper)?;
    let settings = graspkit_inhand::plan::PlanSettings {
        time_limit: Some(std::time::Duration::from_secs_f64(req.time_limit)),
        ..Default::default()
    };
    let mut space =
        graspkit_inhand::plan::InHandSpace::new(mesh, &g, settings).ok_or_else(|| {
            Error::bad_input(format!(
                "{}: no convex hull to plan with",
                req.object.display()
            ))
        })?;
    let start = req.from.resolve("from", &g)?.0.inverse();
    let goal = req.to.resolve("to", &g)?.0.inverse();
    let plan = graspkit_inhand::plan::plan(&mut space, &start, &goal, req.seed).map_err(|which| {
        let source = if which == "start" { req.from.name("from") } else { req.to.name("to") };
        Error::bad_input(format!(
            "{source}: not a grasp the belts can hold (both contacts on the belts, within the jaws' opening, clear of the palm)"
        ))
    })?;
    let execution = match req.execute {
        Some(e) if plan.solved => {
            check_grasp_force(e.grasp_force)?;
            let target = SimObjectSpec {
                mass: e.mass,
                mu: e.mu,
                scale: req.scale,
                ..SimObjectSpec::new(&req.object)
            };
            let body = sim_body(&target, mesh)?;
            let settings = SimSettings {
                mu: e.mu,
                ..SimSettings::default()
            };
            let (run, trajectory) = graspkit_inhand::execute::execute_recorded(
                &g,
                &body,
                &space.object,
                &plan,
                e.grasp_force / 2.0,
                &settings,
                req.record.as_ref().map(|_| 4),
            );
            if let Some(path) = &req.record {
                TrajectoryFile::run(&target, &g, trajectory).write(path, &g, mesh)?;
            }
            Some(run)
        }
        _ => None,
    };
    let mut report = InHandPlanReport {
        plan,
        execution,
        written: Vec::new(),
    };
    if let Some(path) = &req.out {
        write_file(path, report_text(path, &report)?.as_bytes())?;
        report.written.push(path.clone());
    }
    // An unsolved plan is not run, so there is nothing to record.
    if let (Some(path), Some(_)) = (&req.record, &report.execution) {
        report.written.push(path.clone());
    }
    Ok(report)
}

/// Refuses output paths the plan cannot write before planning.
fn check_outputs(req: &InHandPlanRequest) -> Result<()> {
    if let Some(path) = &req.out {
        report_syntax(path)?;
    }
    if req.record.is_some() && req.execute.is_none() {
        return Err(Error::bad_input(
            "--record writes the plan's run in physics: add --execute",
        ));
    }
    check_record(req.record.as_deref())
}

/// YAML for `.yaml`/`.yml`, JSON for `.json`.
fn report_syntax(path: &Path) -> Result<bool> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("yaml" | "yml") => Ok(true),
        Some("json") => Ok(false),
        _ => Err(Error::bad_input(format!(
            "--out {}: the plan is written as .json or .yaml",
            path.display()
        ))),
    }
}

fn report_text(path: &Path, report: &InHandPlanReport) -> Result<String> {
    let internal = |e: &dyn std::fmt::Display| {
        Error::new(crate::ErrorKind::Internal, format!("the plan report: {e}"))
    };
    if report_syntax(path)? {
        serde_saphyr::to_string(report).map_err(|e| internal(&e))
    } else {
        serde_json::to_string_pretty(report).map_err(|e| internal(&e))
    }
}

impl Display for InHandPlanReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = &self.plan;
        if let (true, Some(a), Some(b)) = (p.unreachable, p.start_mode, p.goal_mode) {
            return writeln!(
                f,
                "unreachable: the start is in mode {a}, the goal in mode {b} (which hull surface each finger is on); no primitive sequence carries a finger over the edge between them (see `graspkit inhand modes`)"
            );
        }
        writeln!(
            f,
            "{} in {:.3} s ({} samples, {} nodes): {} steps, {:.1} mm from the goal (10 cm ≡ π rad)",
            if p.solved { "solved" } else { "not solved" },
            p.seconds,
            p.iterations,
            p.nodes,
            p.steps.len(),
            p.error * 1e3
        )?;
        let runs = self.execution.as_ref().map(|e| &e.steps);
        for (k, s) in p.steps.iter().enumerate() {
            write!(
                f,
                "{k:>4}  {:<9} {:>+8.4} {:<3}",
                s.primitive.as_str(),
                s.amount,
                s.primitive.unit_name()
            )?;
            match runs.and_then(|r| r.get(k)) {
                Some(r) => writeln!(f, "  in physics {:.1} mm off the plan", r.error * 1e3)?,
                None => writeln!(f)?,
            }
        }
        if let Some(e) = &self.execution {
            writeln!(
                f,
                "in physics: {:.1} mm from the goal after {:.1} s, {}",
                e.error * 1e3,
                e.seconds,
                if e.held { "still held" } else { "dropped" }
            )?;
        }
        Ok(())
    }
}
