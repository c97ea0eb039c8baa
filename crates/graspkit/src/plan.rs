//! Grasp synthesis as a use case (`graspkit plan`): the request, the planner and budget a
//! gripper gets by default, the optional lift-test validation, and the report.

use crate::error::{Error, ErrorKind, Result};
use crate::object::{object_name, object_properties, prepare_object};
use crate::simulate::{LiftSummary, add_fallback, lift_outcomes};
use crate::validate::plan_validated;
use graspkit_database::ObjectProperties;
use graspkit_grasp_file::{GraspFile, LiftRecord};
use graspkit_gripper::Gripper;
use graspkit_planner::relevance::sort_best_first;
use graspkit_planner::{
    Budget, ContactChoice, PlanContext, PlanObject, PlanReport, Progress, RelevanceOptions,
    StopReason, records,
};
use graspkit_simulation::SimObject;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Duration;

pub use crate::plan_request::{
    BudgetSpec, ObjectSpec, OutputSpec, PlanRequest, PlannerSpec, QualitySpec, RelevanceSpec,
    ValidateOptions,
};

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

/// The contact sets the plan runs with, one plan each: the named one; for `mixed`, every
/// set of the gripper (the Velvet paper's mixed grasps: an equal union of the pinch and
/// envelope plans), or all contacts at once for a planner without an energy; by default
/// the gripper's first set.
fn contact_choices(req: &PlanRequest, g: &Gripper, uses_energy: bool) -> Vec<ContactChoice> {
    let sets = g.contact_sets();
    match req.planner.contacts.as_deref() {
        Some("mixed") if uses_energy && !sets.is_empty() => sets
            .iter()
            .map(|s| ContactChoice::Set(s.name.clone()))
            .collect(),
        Some("mixed") => vec![ContactChoice::All],
        Some(name) => vec![ContactChoice::Set(name.to_string())],
        None => match sets.first() {
            Some(s) => vec![ContactChoice::Set(s.name.clone())],
            None => vec![ContactChoice::All],
        },
    }
}

/// `total` split into `parts` shares differing by at most one, the larger first.
fn shares(total: usize, parts: usize) -> impl Iterator<Item = usize> {
    (0..parts).map(move |k| total / parts + usize::from(k < total % parts))
}

/// One plan per context, each wanting an equal share of `budget.grasps` (and of the time
/// left), merged: the union ranked best first.
fn plan_union(
    planner: &dyn graspkit_planner::Planner,
    contexts: &[PlanContext],
    budget: &Budget,
    seed: u64,
    relevance: &RelevanceOptions,
    progress: &(dyn Fn(&Progress) + Sync),
    interrupted: &(dyn Fn() -> bool + Sync),
) -> PlanReport {
    let start = std::time::Instant::now();
    let wanted = budget.grasps.unwrap_or(usize::MAX);
    let mut reports: Vec<PlanReport> = Vec::new();
    for (k, (ctx, share)) in contexts
        .iter()
        .zip(shares(wanted, contexts.len()))
        .enumerate()
    {
        let time_limit = budget
            .time_limit
            .map(|t| t.saturating_sub(start.elapsed()) / (contexts.len() - k) as u32);
        let part = Budget {
            grasps: budget.grasps.map(|_| share),
            time_limit,
            ..*budget
        };
        let r = graspkit_planner::plan_until(
            planner,
            ctx,
            &part,
            seed,
            relevance,
            progress,
            interrupted,
        );
        let stop = r.stop;
        reports.push(r);
        if stop == StopReason::Interrupted {
            break;
        }
    }
    let mut merged = reports.remove(0);
    for r in reports {
        merged.grasps.extend(r.grasps);
        merged.force_closure += r.force_closure;
        merged.relevant += r.relevant;
        merged.closed += r.closed;
        merged.candidates += r.candidates;
        merged.restarts += r.restarts;
        if merged.stop == StopReason::EnoughGrasps {
            merged.stop = r.stop;
        }
    }
    sort_best_first(&mut merged.grasps, budget.rank);
    merged.elapsed = start.elapsed();
    merged
}

/// Plans grasps as `req` asks (made effective first, [`PlanRequest::effective`]), on the
/// current rayon pool; `progress` sees every batch.
pub fn plan(req: &PlanRequest, progress: &(dyn Fn(&Progress) + Sync)) -> Result<PlanOutcome> {
    let (req, g) = req.effective()?;
    let path = &req.object.mesh;
    let object = prepare_object(path, req.object.scale, &object_name(path))?;
    plan_effective(&req, &g, &object, progress, &|| false)
}

/// Plans grasps on an object already loaded and prepared (at `req.object.scale`; the
/// request's `object.mesh` is only recorded in the grasp file), as [`plan`] does: the same
/// request and object give the same grasps. For callers holding meshes in memory (the
/// Python bindings).
pub fn plan_prepared(
    req: &PlanRequest,
    object: &PlanObject,
    progress: &(dyn Fn(&Progress) + Sync),
) -> Result<PlanOutcome> {
    plan_prepared_until(req, object, progress, &|| false)
}

/// [`plan_prepared`] that stops after the running batch of restarts once `interrupted`
/// says so (the summary's `stop` is then "interrupted"; the grasps found so far are kept).
pub fn plan_prepared_until(
    req: &PlanRequest,
    object: &PlanObject,
    progress: &(dyn Fn(&Progress) + Sync),
    interrupted: &(dyn Fn() -> bool + Sync),
) -> Result<PlanOutcome> {
    let (req, g) = req.effective()?;
    plan_effective(&req, &g, object, progress, interrupted)
}

/// The plan's contexts, one per contact set it runs with ([`contact_choices`]), under the
/// request's quality model.
fn plan_contexts<'a>(
    req: &PlanRequest,
    g: &'a Gripper,
    object: &'a PlanObject,
    kind: crate::PlannerName,
) -> Result<Vec<PlanContext<'a>>> {
    let mut frame = object.frame(req.quality.mu, req.quality.edges);
    if let Some(t) = req.quality.torque_scale {
        frame.model.torque_scale = t;
    }
    let contexts = contact_choices(req, g, kind.uses_energy())
        .iter()
        .map(|choice| PlanContext::new(object, g, frame, choice))
        .collect::<std::result::Result<Vec<_>, _>>()
        .map_err(|e| Error::from_source(ErrorKind::BadInput, e))?;
    if contexts.iter().any(|c| c.contacts.is_empty()) && kind.uses_energy() {
        return Err(Error::bad_input(format!(
            "{} has no virtual contacts, which the {kind:?} planner's energy needs",
            g.name()
        )));
    }
    Ok(contexts)
}

fn plan_effective(
    req: &PlanRequest,
    g: &Gripper,
    object: &PlanObject,
    progress: &(dyn Fn(&Progress) + Sync),
    interrupted: &(dyn Fn() -> bool + Sync),
) -> Result<PlanOutcome> {
    let kind = req
        .planner
        .name
        .expect("an effective request names its planner");
    let path = &req.object.mesh;
    let name = object.name.clone();
    let warnings = object
        .warnings
        .iter()
        .map(|w| format!("{}: {w}", path.display()))
        .collect();
    let contexts = plan_contexts(req, g, object, kind)?;
    let frame = contexts[0].frame;
    let planner = kind.build(&req.planner);
    let relevance = RelevanceOptions {
        distance: req.relevance.distance,
        angle: req.relevance.angle_degrees.to_radians(),
        half_turn_symmetric: req.relevance.half_turn_symmetric.unwrap_or(false),
    };
    let run = |grasps: usize, time_limit: Option<Duration>| {
        let budget = Budget {
            restarts: req
                .budget
                .max_restarts
                .expect("an effective request has a restart cap"),
            grasps: Some(grasps),
            time_limit,
            keep_without_force_closure: req.budget.keep_all,
            min_epsilon: req.quality.min_epsilon,
            rank: req.quality.rank,
        };
        let seed = req.planner.seed;
        plan_union(
            planner.as_ref(),
            &contexts,
            &budget,
            seed,
            &relevance,
            progress,
            interrupted,
        )
    };
    let started = std::time::Instant::now();
    let time_limit = req.budget.time_limit.map(Duration::from_secs_f64);
    let (report, grasps, validation) = match &req.validate {
        None => {
            let report = run(req.budget.grasps, time_limit);
            let grasps = report.grasps.clone();
            (report, grasps, None)
        }
        Some(v) => {
            let (report, held, lifts) = plan_and_lift(req, g, object, v, &run, time_limit)?;
            (report, held, Some(lifts))
        }
    };
    let mesh_name = path.display().to_string();
    let scale = req.object.scale;
    let mut file = records::grasp_file(object, &mesh_name, scale, g, &frame, &grasps);
    let validation = validation.map(|(summary, verdicts): (LiftSummary, Vec<LiftRecord>)| {
        // The file's records are the held grasps, in order: each carries its verdict.
        for (record, lift) in file.grasps.iter_mut().zip(verdicts) {
            record.lift = Some(lift);
        }
        summary
    });
    let no_grasp = report
        .grasps
        .is_empty()
        .then(|| no_grasp_reason(object, g, &report, &req.quality));
    Ok(PlanOutcome {
        summary: PlanSummary {
            planner: planner.name(),
            object: name,
            gripper: g.name().to_string(),
            seconds: started.elapsed().as_secs_f64(),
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
        mesh_file: path.clone(),
        mass: object.mass,
        warnings,
        validation,
        no_grasp,
    })
}

/// The held grasps of a validated plan: the last report, the grasps, and the lift tests'
/// summary with each held grasp's lift record.
type Lifted = (
    PlanReport,
    Vec<graspkit_planner::Grasp>,
    (LiftSummary, Vec<LiftRecord>),
);

/// `plan --validate`: plans with `run`, lift-tests, plans more while too few held
/// ([`plan_validated`]); the report, the held grasps, and the summary with each held
/// grasp's lift record.
fn plan_and_lift(
    req: &PlanRequest,
    g: &Gripper,
    object: &PlanObject,
    v: &ValidateOptions,
    run: &dyn Fn(usize, Option<Duration>) -> PlanReport,
    time_limit: Option<Duration>,
) -> Result<Lifted> {
    let sim = SimObject::new(
        &object.mesh,
        req.object.mass,
        1000.0,
        graspkit_simulation::object::DEFAULT_HULL_DIRECTIONS,
    )
    .map_err(|e| Error::from(e).context(req.object.mesh.display()))?;
    let mass = sim.mass;
    // The hull, with the decomposition for grasps reaching into a concavity
    // (`--collision auto`), added once some grasp needs it.
    let sim = std::cell::RefCell::new(sim);
    let lift = |starts: &[(graspkit_spatial::Pose, Vec<f64>)]| {
        let mut sim = sim.borrow_mut();
        add_fallback(&mut sim, &object.mesh, req.object.mass, 1000.0, g, starts)
            .map_err(|e| Error::from(e).context(req.object.mesh.display()))?;
        Ok(lift_outcomes(g, &sim, starts, v.force, v.mu).0)
    };
    let found = plan_validated(run, &lift, g, req.budget.grasps, time_limit, mass)?;
    let verdicts = found
        .slips
        .iter()
        .map(|&slip| LiftRecord {
            verdict: "held".to_string(),
            slip,
            force: v.force,
            mu: v.mu,
        })
        .collect();
    Ok((found.report, found.held, (found.summary, verdicts)))
}

/// A best guess at why nothing was found, for the user.
fn no_grasp_reason(
    object: &PlanObject,
    g: &Gripper,
    report: &PlanReport,
    q: &QualitySpec,
) -> String {
    let mu = q.mu;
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
            "{} closed grasps touched the object but none reached force closure at mu {mu}{}",
            report.closed,
            if q.min_epsilon > 0.0 {
                format!(" with epsilon >= {}", q.min_epsilon)
            } else {
                String::new()
            }
        )
    }
}
