//! Physics validation as use cases: the lift test of a grasp file (`graspkit simulate
//! lift`), belt pull-in (`graspkit simulate pull-in`), and the trajectory file
//! `graspkit.trajectory/1` they record.

use crate::error::{Error, Result};
use crate::grasp::GraspPoseSource;
use crate::gripper::{GripperRef, resolve_gripper};
use crate::mesh::load_mesh;
pub(crate) use crate::trajectory::check_record;
pub use crate::trajectory::{TRAJECTORY_FORMAT, TrajectoryFile};
use graspkit_geometry::Mesh;
use graspkit_grasp_file::{GraspFile, LiftRecord};
use graspkit_gripper::{ClosingMode, Gripper};
use graspkit_simulation::lift::start_penetration;
use graspkit_simulation::object::{CollisionModel, DEFAULT_HULL_DIRECTIONS};
use graspkit_simulation::{Failure, LiftOptions, LiftOutcome, SimObject, SimSettings};
use graspkit_spatial::Pose;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The object as the simulator takes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimObjectSpec {
    /// Mesh file, metres before `scale`.
    pub object: PathBuf,
    pub scale: f64,
    /// Friction between hand and object.
    pub mu: f64,
    /// kg (None: the volume at `density`).
    pub mass: Option<f64>,
    /// kg/m³.
    pub density: f64,
    /// `auto`, `hull` or `decomposition` (V-HACD, cached).
    pub collision: CollisionKind,
}

impl SimObjectSpec {
    /// The defaults of the simulate commands for `object`.
    pub fn new(object: impl Into<PathBuf>) -> SimObjectSpec {
        SimObjectSpec {
            object: object.into(),
            scale: 1.0,
            mu: 0.8,
            mass: None,
            density: 1000.0,
            collision: CollisionKind::Auto,
        }
    }
}

/// The object's collision shape in the simulator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionKind {
    /// The hull, and for the grasps whose open hand overlaps it (reaching into a
    /// concavity the hull fills, as the planner, checking the mesh, allows) the
    /// decomposition, computed only when some grasp needs it.
    Auto,
    /// The convex hull simplified to 400 support points.
    Hull,
    /// A V-HACD convex decomposition (concave objects), cached under the user's cache
    /// folder (`$XDG_CACHE_HOME/graspkit/vhacd` or `~/.cache/graspkit/vhacd`).
    Decomposition,
}

impl CollisionKind {
    pub const ALL: [CollisionKind; 3] = [
        CollisionKind::Auto,
        CollisionKind::Hull,
        CollisionKind::Decomposition,
    ];
}

/// The decomposition cache folder.
fn cache_dir() -> Option<PathBuf> {
    std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .map(|c| c.join("graspkit").join("vhacd"))
}

/// The object's mesh and its simulation body; errors name the file.
pub fn sim_object(spec: &SimObjectSpec) -> Result<(Mesh, SimObject)> {
    if !(spec.mu.is_finite() && spec.mu >= 0.0) {
        return Err(Error::bad_input(format!(
            "mu must be a finite number >= 0, got {}",
            spec.mu
        )));
    }
    let mesh = load_mesh(&spec.object, spec.scale)?;
    let object = sim_body(spec, &mesh)?;
    Ok((mesh, object))
}

/// The simulation body of `mesh` (already at `spec.scale`) as `spec` asks; `spec.object`
/// names it in errors.
pub fn sim_body(spec: &SimObjectSpec, mesh: &Mesh) -> Result<SimObject> {
    if !(spec.mu.is_finite() && spec.mu >= 0.0) {
        return Err(Error::bad_input(format!(
            "mu must be a finite number >= 0, got {}",
            spec.mu
        )));
    }
    let model = match spec.collision {
        CollisionKind::Auto | CollisionKind::Hull => CollisionModel::Hull,
        CollisionKind::Decomposition => CollisionModel::Decomposition,
    };
    SimObject::with_collision(
        mesh,
        spec.mass,
        spec.density,
        DEFAULT_HULL_DIRECTIONS,
        model,
        cache_dir().as_deref(),
    )
    .map_err(|e| Error::from(e).context(spec.object.display()))
}

/// For [`CollisionKind::Auto`]: when the open hand of any of `starts` overlaps `object`'s
/// hull by more than the lift test allows, gives it the mesh's decomposition (V-HACD,
/// cached; mass properties from `mass` or `density` as the hull's) as its fallback.
pub(crate) fn add_fallback(
    object: &mut SimObject,
    mesh: &Mesh,
    mass: Option<f64>,
    density: f64,
    g: &Gripper,
    starts: &[(Pose, Vec<f64>)],
) -> std::result::Result<(), graspkit_simulation::SimError> {
    if object.fallback.is_some() || object.parts > 1 {
        return Ok(());
    }
    let max = LiftOptions::default().max_start_penetration;
    let overlapping = starts
        .iter()
        .any(|(X_OG, q)| start_penetration(g, object, X_OG, q) > max);
    if overlapping {
        let finer = SimObject::with_collision(
            mesh,
            mass,
            density,
            DEFAULT_HULL_DIRECTIONS,
            CollisionModel::Decomposition,
            cache_dir().as_deref(),
        )?;
        object.fallback = Some(std::sync::Arc::new(finer));
    }
    Ok(())
}

/// How a batch of lift tests went.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LiftSummary {
    pub held: usize,
    pub tested: usize,
    /// The object's mass, kg.
    pub mass: f64,
    pub seconds: f64,
    /// Failures by verdict.
    pub failures: BTreeMap<&'static str, usize>,
    /// Rounds of planning (`plan --validate` plans more while too few grasps hold).
    pub rounds: usize,
    /// Grasps the last round planned.
    pub planned: usize,
}

/// Lift-tests `starts` (`X_OG` and the open posture) with `force` per jaw and friction
/// `mu`, on the current rayon pool.
pub fn lift_outcomes(
    g: &Gripper,
    object: &SimObject,
    starts: &[(Pose, Vec<f64>)],
    force: f64,
    mu: f64,
) -> (Vec<LiftOutcome>, LiftSummary) {
    let options = lift_options(force, mu);
    let t = std::time::Instant::now();
    let outcomes = graspkit_simulation::lift_tests(g, object, starts, &options);
    let mut failures = BTreeMap::new();
    for f in outcomes.iter().filter_map(|o| o.failure) {
        *failures.entry(f.as_str()).or_default() += 1;
    }
    let summary = LiftSummary {
        held: outcomes.iter().filter(|o| o.success).count(),
        tested: outcomes.len(),
        mass: object.mass,
        seconds: t.elapsed().as_secs_f64(),
        failures,
        rounds: 1,
        planned: outcomes.len(),
    };
    (outcomes, summary)
}

fn lift_options(force: f64, mu: f64) -> LiftOptions {
    LiftOptions {
        jaw_force: force,
        settings: SimSettings {
            mu,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    }
}

/// `graspkit simulate lift`: every grasp of a grasp file, from the open hand at its `X_OG`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftRequest {
    pub target: SimObjectSpec,
    pub gripper: GripperRef,
    /// A grasp file of this object and gripper.
    pub grasps: PathBuf,
    /// Squeeze per jaw of a parallel jaw, N.
    pub force: f64,
    /// Write the run of grasp `record_id` here (`.json` or `.glb`).
    pub record: Option<PathBuf>,
    pub record_id: u64,
    /// How the hand closes: floating (`free`) or resting on a table (`on_support`);
    /// None: as the gripper's metadata says (its sidecar's `closing_mode`).
    #[serde(default)]
    pub closing_mode: Option<ClosingMode>,
    /// Store each grasp's verdict in this database: the grasp file must be one exported
    /// from it (its ids the database's, its object and gripper the stored ones).
    #[serde(default)]
    pub db: Option<PathBuf>,
}

/// The gripper of a lift request: `g` with the request's closing mode, if it sets one.
fn with_request_mode(g: Gripper, req: &LiftRequest) -> Gripper {
    match req.closing_mode {
        Some(m) => g.with_closing_mode(m),
        None => g,
    }
}

/// One grasp's verdict.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LiftVerdict {
    pub id: u64,
    pub success: bool,
    pub failure: Option<&'static str>,
    /// The open hand's overlap with the object, metres (penetrates at start only).
    #[serde(skip)]
    pub penetration: Option<f64>,
    /// Metres.
    pub slip: f64,
    pub contact_links: Vec<String>,
    /// Sum of the normal forces after closing, N.
    pub squeeze: f64,
    pub simulated_seconds: f64,
    pub wall_seconds: f64,
    /// How far the object moved while the jaws closed (floating, or standing on the
    /// table: the closing mode), metres.
    pub closing_shift: f64,
    /// Convex parts of the collision shape simulated: 1 for the hull, more for the
    /// decomposition (`--collision auto` takes it where the open hand overlaps the hull).
    pub collision_parts: usize,
}

/// `graspkit simulate lift --json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LiftReport {
    pub object: String,
    pub gripper: String,
    pub mass: f64,
    pub hull_vertices: usize,
    pub collision_parts: usize,
    pub grasps: Vec<LiftVerdict>,
    pub held: usize,
    pub seconds: f64,
    /// The grasp file is for another gripper than the one simulated.
    #[serde(skip)]
    pub warnings: Vec<String>,
    #[serde(skip)]
    pub recorded: Option<PathBuf>,
}

fn verdict(id: u64, o: &LiftOutcome) -> LiftVerdict {
    LiftVerdict {
        id,
        success: o.success,
        failure: o.failure.map(|f| f.as_str()),
        penetration: match o.failure {
            Some(Failure::PenetratesAtStart { depth } | Failure::HandInSupport { depth }) => {
                Some(depth)
            }
            _ => None,
        },
        slip: o.slip,
        contact_links: o.contacts_closed.iter().map(|(n, _)| n.clone()).collect(),
        squeeze: o.contacts_closed.iter().map(|(_, f)| f).sum::<f64>(),
        simulated_seconds: o.simulated,
        wall_seconds: o.wall,
        closing_shift: o.closing_shift,
        collision_parts: o.collision_parts,
    }
}

/// Largest jaw force accepted, newtons: industrial grippers squeeze with hundreds; 1e308
/// overflowed the contact solver into "dropped".
pub const MAX_FORCE: f64 = 1e5;

/// Refuses a joint name in `file`'s grasps that `g` (the file's own gripper) does not
/// have: a misspelt name was silently ignored (issue 13).
fn check_joint_names(path: &Path, file: &GraspFile, g: &Gripper) -> Result<()> {
    for (i, r) in file.grasps.iter().enumerate() {
        if let Some(name) = r
            .joints
            .keys()
            .find(|n| !g.joints().iter().any(|j| &j.name == *n))
        {
            let known: Vec<&str> = g.joints().iter().map(|j| j.name.as_str()).collect();
            return Err(Error::bad_input(format!(
                "{}: grasps[{i}].joints.{name}: no such joint in {} (joints: {})",
                path.display(),
                g.name(),
                known.join(", ")
            )));
        }
    }
    Ok(())
}

/// `graspkit simulate lift`.
pub fn lift(req: &LiftRequest) -> Result<LiftReport> {
    check_lift(req)?;
    let (mesh, object) = sim_object(&req.target)?;
    let g = with_request_mode(resolve_gripper(&req.gripper)?, req);
    let file = GraspFile::read(&req.grasps)?;
    let report = lift_run(req, &g, &mesh, object, &file)?;
    if let Some(db) = &req.db {
        record_verdicts(db, &file, &report, req)?;
    }
    Ok(report)
}

/// Writes the verdicts of `report` (on the grasps of `file`) into the database `db`.
fn record_verdicts(
    db: &Path,
    file: &GraspFile,
    report: &LiftReport,
    req: &LiftRequest,
) -> Result<()> {
    let lifts: Vec<(i64, graspkit_spatial::PoseJson, LiftRecord)> = file
        .grasps
        .iter()
        .zip(&report.grasps)
        .map(|(record, v)| {
            let lift = LiftRecord {
                verdict: v.failure.unwrap_or("held").to_string(),
                slip: v.slip,
                force: req.force,
                mu: req.target.mu,
            };
            (record.id as i64, record.pose, lift)
        })
        .collect();
    let mut db_ = crate::db::open_db(db)?;
    db_.record_lifts(&file.object.name, &file.gripper.name, &lifts)?;
    Ok(())
}

/// [`lift`] on a mesh already loaded (at `req.target.scale`) and a grasp file in memory;
/// `req.target.object` and `req.grasps` only name them in the report and errors. The same
/// mesh and grasps give the same verdicts as [`lift`] (the Python bindings' entry).
pub fn lift_grasps(req: &LiftRequest, mesh: &Mesh, file: &GraspFile) -> Result<LiftReport> {
    check_lift(req)?;
    let object = sim_body(&req.target, mesh)?;
    let g = with_request_mode(resolve_gripper(&req.gripper)?, req);
    lift_run(req, &g, mesh, object, file)
}

fn check_lift(req: &LiftRequest) -> Result<()> {
    if !(req.force.is_finite() && req.force > 0.0 && req.force <= MAX_FORCE) {
        return Err(Error::bad_input(format!(
            "force must be a positive number of newtons up to {MAX_FORCE:e}, got {}",
            req.force
        )));
    }
    check_record(req.record.as_deref())
}

fn lift_run(
    req: &LiftRequest,
    g: &Gripper,
    mesh: &Mesh,
    mut object: SimObject,
    file: &GraspFile,
) -> Result<LiftReport> {
    let object_name = req.target.object.display().to_string();
    let mut warnings = Vec::new();
    if file.gripper.name != g.name() {
        warnings.push(format!(
            "{}: the grasps are for '{}', simulating '{}'",
            req.grasps.display(),
            file.gripper.name,
            g.name()
        ));
    } else {
        check_joint_names(&req.grasps, file, g)?;
    }
    let mut starts = Vec::with_capacity(file.grasps.len());
    for r in &file.grasps {
        let X_OG = Pose::try_from(r.pose).map_err(|e| {
            Error::bad_input(format!(
                "{}: grasp {}: pose.{e}",
                req.grasps.display(),
                r.id
            ))
        })?;
        starts.push((X_OG, g.open_posture()));
    }
    if req.target.collision == CollisionKind::Auto {
        let t = &req.target;
        add_fallback(&mut object, mesh, t.mass, t.density, g, &starts)
            .map_err(|e| Error::from(e).context(t.object.display()))?;
    }
    let (outcomes, summary) = lift_outcomes(g, &object, &starts, req.force, req.target.mu);
    let mut recorded = None;
    if let Some(path) = &req.record {
        let Some(k) = file.grasps.iter().position(|r| r.id == req.record_id) else {
            return Err(Error::bad_input(format!(
                "--record-id {}: no such grasp in {}",
                req.record_id,
                req.grasps.display()
            )));
        };
        let run = graspkit_simulation::lift_test(
            g,
            &object,
            &starts[k].0,
            &starts[k].1,
            &LiftOptions {
                record_every: Some(4),
                ..lift_options(req.force, req.target.mu)
            },
        );
        let file = TrajectoryFile {
            format: TRAJECTORY_FORMAT.to_string(),
            object: req.target.object.display().to_string(),
            scale: req.target.scale,
            gripper: g.name().to_string(),
            grasp_id: Some(req.record_id),
            verdict: Some(run.failure.map_or("held", |f| f.as_str()).to_string()),
            trajectory: run.trajectory,
        };
        file.write(path, g, mesh)?;
        recorded = Some(path.clone());
    }
    Ok(LiftReport {
        object: object_name,
        gripper: g.name().to_string(),
        mass: object.mass,
        hull_vertices: object.hull_vertices,
        collision_parts: object.parts,
        grasps: file
            .grasps
            .iter()
            .zip(&outcomes)
            .map(|(r, o)| verdict(r.id, o))
            .collect(),
        held: summary.held,
        seconds: summary.seconds,
        warnings,
        recorded,
    })
}

/// `graspkit simulate pull-in`: belts pull a fingertip grasp into the hand.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PullInRequest {
    pub target: SimObjectSpec,
    /// A gripper with belts.
    pub gripper: GripperRef,
    /// The grasp: `X_OG` and joints, a grasp pose file or the pose.
    pub pose: GraspPoseSource,
    /// Belt surface speed, m/s.
    pub belt_speed: f64,
    /// Seconds the belts run.
    pub duration: f64,
    pub record: Option<PathBuf>,
}

impl PullInRequest {
    /// `graspkit simulate pull-in`'s defaults: `velvet`, belts at 0.05 m/s for 2 s.
    pub fn new(object: impl Into<PathBuf>, pose: GraspPoseSource) -> PullInRequest {
        PullInRequest {
            target: SimObjectSpec::new(object),
            gripper: GripperRef::named("velvet"),
            pose,
            belt_speed: 0.05,
            duration: 2.0,
            record: None,
        }
    }
}

/// What the belts did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PullInReport {
    pub contacts_before: Vec<String>,
    pub contacts_after: Vec<String>,
    /// Toward the palm, metres.
    pub travel: f64,
    /// The pull away from the palm the grasp resisted, N (`pull_out_limit` when it never
    /// let go).
    pub pull_out_before: f64,
    pub pull_out_after: f64,
    pub pull_out_limit: f64,
    pub q_before: Vec<f64>,
    pub q_after: Vec<f64>,
    #[serde(skip)]
    pub recorded: Option<PathBuf>,
}

/// `graspkit simulate pull-in`.
pub fn pull_in(req: &PullInRequest) -> Result<PullInReport> {
    check_pull_in(req)?;
    pull_in_on(req, &load_mesh(&req.target.object, req.target.scale)?)
}

fn check_pull_in(req: &PullInRequest) -> Result<()> {
    let ok = req.belt_speed.is_finite() && req.duration.is_finite() && req.duration > 0.0;
    if !ok {
        return Err(Error::bad_input(
            "duration must be > 0 seconds and the belt speed finite",
        ));
    }
    check_record(req.record.as_deref())
}

/// [`pull_in`] on `mesh` (already at `req.target.scale`; `req.target.object` names it in
/// errors and recordings).
pub fn pull_in_on(req: &PullInRequest, mesh: &Mesh) -> Result<PullInReport> {
    check_pull_in(req)?;
    let object = sim_body(&req.target, mesh)?;
    let g = resolve_gripper(&req.gripper)?;
    let (X_OG, q0) = req.pose.resolve("pose", &g)?;
    let options = graspkit_simulation::PullInOptions {
        belt_speed: req.belt_speed,
        duration: req.duration,
        settings: SimSettings {
            mu: req.target.mu,
            ..SimSettings::default()
        },
        record_every: req.record.as_ref().map(|_| 4),
        ..Default::default()
    };
    let r = graspkit_simulation::pull_in(&g, &object, &X_OG, &q0, &options)
        .map_err(|e| Error::from(e).context(req.pose.name("pose")))?;
    if let Some(path) = &req.record {
        TrajectoryFile::run(&req.target, &g, r.trajectory.clone()).write(path, &g, mesh)?;
    }
    let links = |c: &[(String, f64)]| c.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    Ok(PullInReport {
        contacts_before: links(&r.contacts_before),
        contacts_after: links(&r.contacts_after),
        travel: r.travel,
        pull_out_before: r.pull_out_before,
        pull_out_after: r.pull_out_after,
        pull_out_limit: options.pull_max,
        q_before: r.q_before,
        q_after: r.q_after,
        recorded: req.record.clone(),
    })
}
