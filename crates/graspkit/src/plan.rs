//! Grasp synthesis as a use case (`graspkit plan`): the request, the planner and budget a
//! gripper gets by default, the optional lift-test validation, and the report.

use crate::error::{Error, Result};
use crate::gripper::{GripperRef, resolve_gripper};
use crate::object::{object_name, object_properties, prepare_object};
use crate::planners::PlannerName;
use crate::quality::check_friction;
use crate::simulate::{LiftSummary, lift_outcomes};
use graspkit_database::ObjectProperties;
use graspkit_grasp_file::GraspFile;
use graspkit_gripper::Gripper;
use graspkit_planner::{
    Budget, ContactChoice, PlanContext, PlanObject, PlanReport, Progress, RelevanceOptions, records,
};
use graspkit_simulation::SimObject;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Duration;

/// A planning request. Defaults (`PlanRequest::new`) are those of `graspkit plan`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// Mesh file (STL, OBJ, PLY), metres before `scale`.
    pub object: PathBuf,
    pub scale: f64,
    pub gripper: GripperRef,
    /// None: the gripper's default ([`PlannerName::default_for`]).
    pub planner: Option<PlannerName>,
    /// Distinct grasps wanted; planning stops once it has them.
    pub grasps: usize,
    /// None: the planner's default ([`PlannerName::default_restarts`]).
    pub restarts: Option<u64>,
    /// SA steps per restart.
    pub steps: Option<u64>,
    /// Wall-time limit, seconds (makes the output machine-dependent).
    pub time_limit: Option<f64>,
    pub seed: u64,
    /// Friction coefficient and cone edges of the quality metric.
    pub mu: f64,
    pub edges: usize,
    /// Virtual contact set for the energy (a set name or `mixed`; None: the first set).
    pub contacts: Option<String>,
    /// Relevance filter: frames closer than this (metres) ...
    pub merge_distance: f64,
    /// ... with every pair of axes within this angle (degrees) are the same grasp.
    pub merge_angle: f64,
    /// Also keep closed grasps without force closure.
    pub keep_all: bool,
    /// Lift-test the grasps and keep only those held.
    pub validate: Option<ValidateOptions>,
}

impl PlanRequest {
    /// The request `graspkit plan --object OBJECT --gripper GRIPPER` makes.
    pub fn new(object: impl Into<PathBuf>, gripper: GripperRef) -> PlanRequest {
        PlanRequest {
            object: object.into(),
            scale: 1.0,
            gripper,
            planner: None,
            grasps: 300,
            restarts: None,
            steps: None,
            time_limit: None,
            seed: 1,
            mu: graspkit_quality::DEFAULT_MU,
            edges: graspkit_quality::DEFAULT_EDGES,
            contacts: None,
            merge_distance: 0.01,
            merge_angle: 20.0,
            keep_all: false,
            validate: None,
        }
    }
}

/// The lift test `plan` runs on its grasps.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValidateOptions {
    /// Squeeze per jaw of a parallel jaw, N.
    pub force: f64,
    pub mu: f64,
    /// kg (None: the mesh's volume at 1000 kg/m³).
    pub mass: Option<f64>,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions {
            force: 40.0,
            mu: 0.8,
            mass: None,
        }
    }
}

/// How a plan went; `graspkit plan --json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanSummary {
    pub planner: &'static str,
    pub object: String,
    pub gripper: String,
    pub seconds: f64,
    pub restarts: u64,
    /// Why planning stopped.
    pub stop: &'static str,
    pub candidates: u64,
    pub closed: usize,
    pub force_closure: usize,
    pub relevant: usize,
    pub written: usize,
    pub best_epsilon: Option<f64>,
}

/// Everything a plan produced.
#[derive(Clone, Debug)]
pub struct PlanOutcome {
    pub summary: PlanSummary,
    /// The grasps, best first, as a grasp file.
    pub file: GraspFile,
    /// The object's mesh file and mass properties (at 1000 kg/m³), for the database.
    pub mesh_file: PathBuf,
    pub mass: graspkit_geometry::mass::MassProperties,
    /// Found while preparing the object (open mesh, millimetres, ...).
    pub warnings: Vec<String>,
    pub validation: Option<LiftSummary>,
    /// Why nothing was found, when nothing was.
    pub no_grasp: Option<String>,
}

impl PlanOutcome {
    /// What the database records of the object: its mesh file's SHA-256 (read only now,
    /// when it is stored) and its mass properties.
    pub fn object_properties(&self) -> ObjectProperties {
        object_properties(Some(&self.mesh_file), &self.mass)
    }
}

fn check(req: &PlanRequest) -> Result<()> {
    if !(req.scale.is_finite() && req.scale > 0.0) {
        return Err(Error::bad_input("scale must be a positive number"));
    }
    check_friction(req.mu, req.edges)?;
    if req.time_limit.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
        return Err(Error::bad_input(
            "time limit must be a positive number of seconds",
        ));
    }
    let merge_ok = req.merge_distance.is_finite()
        && req.merge_distance >= 0.0
        && (0.0..=180.0).contains(&req.merge_angle);
    if !merge_ok {
        return Err(Error::bad_input(
            "merge distance must be >= 0 metres and merge angle between 0 and 180 degrees",
        ));
    }
    if let Some(v) = &req.validate {
        let ok = v.force.is_finite() && v.force > 0.0 && v.mu.is_finite() && v.mu >= 0.0;
        if !ok {
            return Err(Error::bad_input(
                "validation force must be > 0 and its mu >= 0",
            ));
        }
    }
    Ok(())
}

/// The planner for the request, checked against the gripper.
fn planner_for(req: &PlanRequest, g: &Gripper) -> Result<PlannerName> {
    let kind = match req.planner {
        Some(p) => p,
        None => PlannerName::default_for(g)?,
    };
    if kind.needs_jaw() && g.max_jaw_opening().is_none() {
        return Err(Error::bad_input(format!(
            "--planner antipodal needs a parallel jaw; {} is not one (use sa or normal)",
            g.name
        )));
    }
    Ok(kind)
}

/// The energy's contact set: the named one, all (`mixed`), or the gripper's first.
fn contact_choice(req: &PlanRequest, g: &Gripper) -> ContactChoice {
    match req.contacts.as_deref() {
        Some("mixed") => ContactChoice::Mixed,
        Some(name) => ContactChoice::Set(name.to_string()),
        None => match g.contact_sets.first() {
            Some(s) => ContactChoice::Set(s.name.clone()),
            None => ContactChoice::Mixed,
        },
    }
}

/// Plans grasps as `req` asks, on the current rayon pool; `progress` sees every batch.
pub fn plan(req: &PlanRequest, progress: &(dyn Fn(&Progress) + Sync)) -> Result<PlanOutcome> {
    let g = resolve_gripper(&req.gripper)?;
    check(req)?;
    let kind = planner_for(req, &g)?;
    let choice = contact_choice(req, &g);
    let name = object_name(&req.object);
    let object = prepare_object(&req.object, req.scale, &name)?;
    let warnings = object
        .warnings
        .iter()
        .map(|w| format!("{}: {w}", req.object.display()))
        .collect();
    let frame = object.frame(req.mu, req.edges);
    let ctx = PlanContext::new(&object, &g, frame, &choice).map_err(Error::bad_input)?;
    if ctx.contacts.is_empty() && kind.uses_energy() {
        return Err(Error::bad_input(format!(
            "{} has no virtual contacts, which the {kind:?} planner's energy needs",
            g.name
        )));
    }
    let planner = kind.build(req.steps);
    let budget = Budget {
        restarts: req.restarts.unwrap_or(kind.default_restarts()),
        // When validating, plan twice as many so that up to `grasps` survive the lift test.
        grasps: Some(if req.validate.is_some() {
            req.grasps.saturating_mul(2)
        } else {
            req.grasps
        }),
        time_limit: req.time_limit.map(Duration::from_secs_f64),
        keep_without_force_closure: req.keep_all,
    };
    let relevance = RelevanceOptions {
        distance: req.merge_distance,
        angle: req.merge_angle.to_radians(),
        half_turn_symmetric: g.max_jaw_opening().is_some(),
    };
    let report = graspkit_planner::plan(
        planner.as_ref(),
        &ctx,
        &budget,
        req.seed,
        &relevance,
        progress,
    );
    let mut grasps = report.grasps.clone();
    let mut validation = None;
    if let Some(v) = &req.validate {
        let (kept, summary) = validate_grasps(req, v, &object, &g, grasps)?;
        grasps = kept;
        grasps.truncate(req.grasps);
        validation = Some(summary);
    }
    let mesh_name = req.object.display().to_string();
    let file = records::grasp_file(&object, &mesh_name, req.scale, &g, &frame, &grasps);
    let no_grasp = report
        .grasps
        .is_empty()
        .then(|| no_grasp_reason(&object, &g, &report, req.mu));
    Ok(PlanOutcome {
        summary: PlanSummary {
            planner: planner.name(),
            object: name,
            gripper: g.name.clone(),
            seconds: report.elapsed.as_secs_f64(),
            restarts: report.restarts,
            stop: report.stop.as_str(),
            candidates: report.candidates,
            closed: report.closed,
            force_closure: report.force_closure,
            relevant: report.relevant,
            written: grasps.len(),
            best_epsilon: grasps.first().map(|g| g.epsilon),
        },
        file,
        mesh_file: req.object.clone(),
        mass: object.mass,
        warnings,
        validation,
        no_grasp,
    })
}

/// The grasps that pass the lift test, in their order, and how the test went.
fn validate_grasps(
    req: &PlanRequest,
    v: &ValidateOptions,
    object: &PlanObject,
    g: &Gripper,
    grasps: Vec<graspkit_planner::Grasp>,
) -> Result<(Vec<graspkit_planner::Grasp>, LiftSummary)> {
    let sim = SimObject::new(
        &object.mesh,
        v.mass,
        1000.0,
        graspkit_simulation::object::DEFAULT_HULL_DIRECTIONS,
    )
    .map_err(|e| Error::from(e).context(req.object.display()))?;
    let starts: Vec<_> = grasps.iter().map(|x| (x.X_OG, g.open_posture())).collect();
    let (outcomes, summary) = lift_outcomes(g, &sim, &starts, v.force, v.mu);
    let kept = grasps
        .into_iter()
        .zip(&outcomes)
        .filter(|(_, o)| o.success)
        .map(|(x, _)| x)
        .collect();
    Ok((kept, summary))
}

/// A best guess at why nothing was found, for the user.
fn no_grasp_reason(object: &PlanObject, g: &Gripper, report: &PlanReport, mu: f64) -> String {
    if let Some(open) = g.max_jaw_opening() {
        let (lo, hi) = object.mesh.bounding_box();
        let smallest = (hi - lo).min_element();
        if smallest > open {
            return format!(
                "the object's smallest extent ({smallest:.3} m) is wider than the jaws open ({open:.3} m)"
            );
        }
    }
    if report.closed == 0 {
        format!(
            "no closing touched the object without collision in {} candidates; check the scale (the object is {:.3} m across) and the contact set",
            report.candidates,
            2.0 * object.bounding_radius
        )
    } else {
        format!(
            "{} closed grasps touched the object but none reached force closure at mu {mu}",
            report.closed
        )
    }
}
