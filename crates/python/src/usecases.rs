//! The use cases on a mesh: `evaluate`, `plan`, `simulate_lift`.

use crate::convert::{Report, detached, pose_arg, released, report_opt};
use crate::errors::{IntoPy, input};
use crate::grasps::{PyGraspFile, grasps_arg};
use crate::gripper::{PyGripper, gripper_arg};
use crate::mesh::PyMesh;
use graspkit::Progress;
use graspkit::grasp::{evaluate_prepared, joint_values};
use graspkit::plan::{PlanOutcome, PlanRequest, ValidateOptions};
use graspkit::simulate::{CollisionKind, LiftRequest, SimObjectSpec, lift_grasps};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Mutex;

/// The library value serialized as `name` (the names the CLI's flags and the launch file
/// take), or an error listing `choices`.
fn named<T: serde::de::DeserializeOwned>(name: &str, what: &str, choices: &str) -> PyResult<T> {
    serde_json::from_value(serde_json::Value::String(name.to_string()))
        .map_err(|_| input(format!("{what}: expected {choices}, got '{name}'")))
}

/// Joint values: None (open), a dict by joint name, or an array of all of them.
fn joints_arg(obj: Option<&Bound<'_, PyAny>>, g: &PyGripper) -> PyResult<Vec<f64>> {
    let g = &g.gripper;
    let named: BTreeMap<String, f64> = match obj {
        None => BTreeMap::new(),
        Some(o) if o.is_instance_of::<PyDict>() => o.extract()?,
        Some(o) => {
            let v = crate::convert::vector(o, g.joints().len(), "joints")?;
            g.joints().iter().map(|j| j.name.clone()).zip(v).collect()
        }
    };
    joint_values("joints", g, &named).py_err()
}

/// The hand at `X_OG` (`pose`: the grasp frame G in the mesh's frame O, a 4×4 matrix or
/// `(position, quaternion_xyzw)`) with `joints` (None: open; a dict by name or an array),
/// closed onto the object first when `close`: contacts, epsilon, volume, force closure,
/// joints and collisions, as `graspkit grasp eval --json` reports them.
#[pyfunction]
#[pyo3(signature = (object, gripper, pose, *, joints = None, close = true, mu = 0.5, edges = 8))]
#[allow(clippy::too_many_arguments)] // Python keyword arguments.
pub fn evaluate(
    py: Python<'_>,
    object: &PyMesh,
    gripper: &Bound<'_, PyAny>,
    pose: &Bound<'_, PyAny>,
    joints: Option<&Bound<'_, PyAny>>,
    close: bool,
    mu: f64,
    edges: usize,
) -> PyResult<Report> {
    let g = gripper_arg(gripper)?;
    let X_OG = pose_arg(pose, "pose")?;
    let q = joints_arg(joints, &g)?;
    let prepared = object.prepared();
    let r = released(py, || {
        evaluate_prepared(&prepared, &g.gripper, &X_OG, &q, close, (mu, edges))
    })?;
    let xyz = |p: &graspkit::Xyz| [p.x, p.y, p.z];
    let points = r.contacts.iter().flat_map(|c| xyz(&c.point)).collect();
    let normals = r.contacts.iter().flat_map(|c| xyz(&c.normal)).collect();
    // In the gripper's joint order (the dict is by name and holds every joint).
    let joint_values = (g.gripper.joints().iter())
        .map(|j| r.joints.get(&j.name).copied().unwrap_or(f64::NAN))
        .collect();
    let k = r.contacts.len();
    Ok(Report::of(py, "EvalReport", &r)?
        .with_array("contact_points", &[k, 3], points)
        .with_array("contact_normals", &[k, 3], normals)
        .with_array("joint_values", &[g.gripper.joints().len()], joint_values))
}

/// What a plan produced.
#[pyclass(module = "graspkit", frozen, name = "PlanResult")]
pub struct PlanResult {
    grasps: Py<PyGraspFile>,
    summary: Py<Report>,
    validation: Option<Py<Report>>,
    warnings: Vec<String>,
    no_grasp: Option<String>,
}

#[pymethods]
impl PlanResult {
    /// The grasps, best first.
    #[getter]
    fn grasps(&self, py: Python<'_>) -> Py<PyGraspFile> {
        self.grasps.clone_ref(py)
    }

    /// Planner, restarts, why it stopped, candidates, force-closure and written counts,
    /// best epsilon, seconds (`graspkit plan --json`).
    #[getter]
    fn summary(&self, py: Python<'_>) -> Py<Report> {
        self.summary.clone_ref(py)
    }

    /// The lift tests of `validate=True`, else None.
    #[getter]
    fn validation(&self, py: Python<'_>) -> Option<Py<Report>> {
        self.validation.as_ref().map(|r| r.clone_ref(py))
    }

    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// Why nothing was found, when nothing was.
    #[getter]
    fn no_grasp(&self) -> Option<String> {
        self.no_grasp.clone()
    }

    fn __len__(&self) -> usize {
        self.grasps.get().file.grasps.len()
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let f = &self.grasps.bind(py).get().file;
        format!(
            "PlanResult(object={:?}, gripper={:?}, grasps={})",
            f.object.name,
            f.gripper.name,
            f.grasps.len()
        )
    }
}

/// The request: a launch file (or defaults), then `settings` (dotted keys, as `--set`),
/// then the keyword arguments given.
#[derive(Default)]
pub struct PlanArgs {
    pub config: Option<PathBuf>,
    pub planner: Option<String>,
    pub grasps: Option<usize>,
    pub seed: Option<u64>,
    pub max_restarts: Option<u64>,
    pub time_limit: Option<f64>,
    pub mu: Option<f64>,
    pub edges: Option<usize>,
    pub min_epsilon: Option<f64>,
    pub rank: Option<String>,
    pub contacts: Option<String>,
    pub keep_all: bool,
    pub validate: bool,
}

fn request(
    a: &PlanArgs,
    settings: Option<&Bound<'_, PyDict>>,
    object: &PyMesh,
    g: &PyGripper,
) -> PyResult<PlanRequest> {
    let mut r = match &a.config {
        Some(p) => PlanRequest::load(p).py_err()?,
        None => PlanRequest::default(),
    };
    if let Some(s) = settings {
        for (k, v) in s.iter() {
            let key: String = k.extract()?;
            let value: String = v.str()?.extract()?;
            r.set(&key, &value).py_err()?;
        }
    }
    r.object.mesh = object.recorded_path();
    r.object.scale = object.scale;
    r.gripper = g.reference.clone();
    if let Some(p) = &a.planner {
        r.planner.name = Some(named(p, "planner", "sa, normal or antipodal")?);
    }
    if let Some(s) = a.seed {
        r.planner.seed = s;
    }
    if let Some(n) = a.grasps {
        r.budget.grasps = n;
    }
    if a.max_restarts.is_some() {
        r.budget.max_restarts = a.max_restarts;
    }
    if a.time_limit.is_some() {
        r.budget.time_limit = a.time_limit;
    }
    if let Some(m) = a.mu {
        r.quality.mu = m;
    }
    if let Some(e) = a.edges {
        r.quality.edges = e;
    }
    if let Some(e) = a.min_epsilon {
        r.quality.min_epsilon = e;
    }
    if let Some(k) = &a.rank {
        r.quality.rank = named(k, "rank", "epsilon or energy")?;
    }
    if a.contacts.is_some() {
        r.planner.contacts = a.contacts.clone();
    }
    r.budget.keep_all |= a.keep_all;
    if a.validate && r.validate.is_none() {
        r.validate = Some(ValidateOptions::default());
    }
    Ok(r)
}

/// Plans grasps on `object` with `gripper` (its default planner unless `planner` names
/// one: `sa`, `normal`, `antipodal`). `config` is a launch file (docs/plan-config.md),
/// `settings` a dict of its dotted keys (as `--set`); keyword arguments override both.
/// The same seed and budget give the same grasps as `graspkit plan` (byte-identical grasp
/// file), whatever `threads`. The GIL is released while planning; `progress`, if given,
/// is called with a dict after every batch of restarts; Ctrl-C stops at the next batch.
pub fn run_plan(
    py: Python<'_>,
    object: &PyMesh,
    gripper: &Bound<'_, PyAny>,
    args: &PlanArgs,
    settings: Option<&Bound<'_, PyDict>>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<PlanResult> {
    let g = gripper_arg(gripper)?;
    let req = request(args, settings, object, &g)?;
    let prepared = object.prepared();
    let failure: Mutex<Option<PyErr>> = Mutex::new(None);
    let on_progress = |p: &Progress| {
        Python::attach(|py| {
            let outcome = (|| -> PyResult<()> {
                if let Some(cb) = &progress {
                    cb.call1(py, (progress_dict(py, p)?,))?;
                }
                py.check_signals()
            })();
            if let Err(e) = outcome {
                failure.lock().expect("progress lock").get_or_insert(e);
            }
        })
    };
    let stop = || failure.lock().expect("progress lock").is_some();
    let outcome = detached(py, threads, || {
        graspkit::plan::plan_prepared_until(&req, &prepared, &on_progress, &stop)
    });
    if let Some(e) = failure.lock().expect("progress lock").take() {
        return Err(e);
    }
    plan_result(py, outcome?)
}

fn progress_dict<'py>(py: Python<'py>, p: &Progress) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("restarts_done", p.restarts_done)?;
    d.set_item("restarts_total", p.restarts_total)?;
    d.set_item("candidates", p.candidates)?;
    d.set_item("force_closure", p.force_closure)?;
    d.set_item("relevant", p.relevant)?;
    d.set_item("best_epsilon", p.best_epsilon)?;
    Ok(d)
}

fn plan_result(py: Python<'_>, o: PlanOutcome) -> PyResult<PlanResult> {
    let validation = report_opt(py, "LiftSummary", o.validation.as_ref())?;
    Ok(PlanResult {
        summary: Py::new(py, Report::of(py, "PlanSummary", &o.summary)?)?,
        validation: validation.map(|v| Py::new(py, v)).transpose()?,
        warnings: o.warnings,
        no_grasp: o.no_grasp,
        grasps: Py::new(py, PyGraspFile { file: o.file })?,
    })
}

/// The lift test (`graspkit simulate lift`): each grasp from the open hand at its `X_OG`
/// closes (parallel jaws with `force` N per jaw), lifts 10 cm, shakes and holds, on
/// rapier3d with friction `mu`; the object weighs `mass` kg (None: its volume at
/// `density` kg/m³). `grasps` is a `GraspFile` or a path. `record` (a `.json` or `.glb`
/// path) writes the run of grasp `record_id` (read it back with `Trajectory.load`).
/// Returns the verdicts as `simulate lift --json` prints them.
#[pyfunction]
#[pyo3(signature = (object, gripper, grasps, *, force = 40.0, mu = 0.8, mass = None,
    density = 1000.0, collision = "auto", record = None, record_id = 0, closing_mode = None,
    threads = None))]
#[allow(clippy::too_many_arguments)] // Python keyword arguments.
pub fn simulate_lift(
    py: Python<'_>,
    object: &PyMesh,
    gripper: &Bound<'_, PyAny>,
    grasps: &Bound<'_, PyAny>,
    force: f64,
    mu: f64,
    mass: Option<f64>,
    density: f64,
    collision: &str,
    record: Option<PathBuf>,
    record_id: u64,
    closing_mode: Option<&str>,
    threads: Option<usize>,
) -> PyResult<Report> {
    let g = gripper_arg(gripper)?;
    let (file, grasps_name) = grasps_arg(grasps)?;
    let closing_mode = closing_mode
        .map(|m| named(m, "closing_mode", "free or on_support"))
        .transpose()?;
    let collision: CollisionKind = named(collision, "collision", "auto, hull or decomposition")?;
    let req = LiftRequest {
        target: SimObjectSpec {
            object: object.recorded_path(),
            scale: object.scale,
            mu,
            mass,
            density,
            collision,
        },
        gripper: g.reference.clone(),
        grasps: grasps_name,
        force,
        record,
        record_id,
        closing_mode,
        db: None,
    };
    let mesh = object.mesh.clone();
    let r = detached(py, threads, || lift_grasps(&req, &mesh, &file))?;
    Report::of(py, "LiftReport", &r)
}
