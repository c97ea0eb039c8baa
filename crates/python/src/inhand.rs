//! In-hand manipulation with belt fingers (the BOP gripper): `inhand_primitive`,
//! `inhand_capability`, `inhand_plan`, `inhand_modes`; and the belts pulling a fingertip grasp in,
//! `simulate_pull_in`.

use crate::convert::{Report, detached, merged_request, pose_arg, released};
use crate::errors::input;
use crate::gripper::gripper_arg;
use crate::mesh::PyMesh;
use graspkit::grasp::{GraspPoseFile, GraspPoseSource};
use graspkit::inhand::{
    CapabilityRequest, InHandModesRequest, InHandPlanRequest, Primitive, PrimitiveRequest,
    capability_on, modes_on, plan_on, primitive_on,
};
use graspkit::simulate::{PullInRequest, pull_in_on};
use graspkit::{Mesh, PoseJson};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

/// The simulated object: a `Mesh` (any, from a file or from arrays), or a path read as
/// `Mesh.load` reads it. Returns what names it in reports and recordings, its scale and
/// the mesh at that scale.
pub fn sim_mesh(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<(PathBuf, f64, Arc<Mesh>)> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        let m = m.get();
        return Ok((m.recorded_path(), m.scale, m.mesh.clone()));
    }
    let path: PathBuf = obj
        .extract()
        .map_err(|_| input("object: expected a graspkit.Mesh or a path"))?;
    let mesh = released(py, || graspkit::mesh::load_mesh(&path, 1.0))?;
    Ok((path, 1.0, Arc::new(mesh)))
}

/// A grasp: a pose file's path, or `X_OG` (a 4×4 matrix or `(position, quaternion_xyzw)`)
/// with `joints` by name (radians or metres; the others open).
pub fn grasp_arg(
    obj: &Bound<'_, PyAny>,
    joints: Option<BTreeMap<String, f64>>,
    what: &str,
) -> PyResult<GraspPoseSource> {
    // Checked here: a NaN would reach the request's deserializer as a JSON null.
    if let Some((joint, _)) = joints.iter().flatten().find(|(_, v)| !v.is_finite()) {
        return Err(input(format!(
            "{what}: joints.{joint}: value must be finite"
        )));
    }
    if let Ok(path) = obj.extract::<PathBuf>() {
        if joints.is_some() {
            return Err(input(format!(
                "{what}: joints go in the pose file when the grasp is a file"
            )));
        }
        return Ok(GraspPoseSource::File(path));
    }
    let X_OG = pose_arg(obj, what)?;
    let PoseJson {
        position,
        orientation,
    } = PoseJson::from(&X_OG);
    Ok(GraspPoseSource::Given(GraspPoseFile {
        position,
        orientation,
        joints: joints.unwrap_or_default(),
    }))
}

/// Runs a belt primitive on a held object in physics, as `graspkit inhand primitive`:
/// `primitive` is `translate` (along z of G, `amount` metres), `pitch` (about x) or `roll`
/// (about y, `amount` radians), the hand at `pose` (`X_OG`; None: G at the mesh frame).
/// Keyword arguments are the request's fields with the CLI's defaults: `gripper`
/// `{"name": "bop"}`, `closed_loop` True, `grasp_force` 20 N (twice one finger's),
/// `trials` 1, `seed` 0, `perturb_position` (m) and `perturb_angle` (rad) 0, `gravity`
/// True, `record` (a `.json` or `.glb` path), `target` (`mu` 0.8, `mass`, `density`,
/// `collision`).
#[pyfunction]
#[pyo3(signature = (object, primitive, amount, *, pose = None, threads = None, **options))]
pub fn inhand_primitive(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    primitive: &str,
    amount: f64,
    pose: Option<&Bound<'_, PyAny>>,
    threads: Option<usize>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let which: Primitive = serde_json::from_value(serde_json::Value::String(primitive.into()))
        .map_err(|_| {
            input(format!(
                "primitive: expected translate, pitch or roll, got '{primitive}'"
            ))
        })?;
    let (path, scale, mesh) = sim_mesh(py, object)?;
    let mut defaults = PrimitiveRequest::new(path, which, amount);
    defaults.target.scale = scale;
    defaults.pose = pose.map(|p| grasp_arg(p, None, "pose")).transpose()?;
    let req: PrimitiveRequest = merged_request(py, "inhand_primitive", &defaults, options)?;
    let r = detached(py, threads, || primitive_on(&req, &mesh))?;
    Report::of(py, "PrimitiveReport", &r)
}

/// Which primitives can move the object at a grasp (`graspkit inhand capability`): the
/// force along z and torques about x and y the belts deliver, sliding, against the
/// object's weight. Keyword arguments as `inhand_primitive`'s (`grasp_force` 40 N).
#[pyfunction]
#[pyo3(signature = (object, *, pose = None, **options))]
pub fn inhand_capability(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    pose: Option<&Bound<'_, PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let (path, scale, mesh) = sim_mesh(py, object)?;
    let mut defaults = CapabilityRequest::new(path);
    defaults.target.scale = scale;
    defaults.pose = pose.map(|p| grasp_arg(p, None, "pose")).transpose()?;
    let req: CapabilityRequest = merged_request(py, "inhand_capability", &defaults, options)?;
    let r = released(py, || capability_on(&req, &mesh))?;
    Report::of(py, "CapabilityReport", &r)
}

/// A grasp-to-grasp plan of belt primitives (`graspkit inhand plan`, RRT-Connect over a
/// quasi-static model) from `start` to `goal` (`X_OG` each: 4×4, `(position,
/// quaternion_xyzw)` or a pose file). Keyword arguments: `gripper` `{"name": "bop"}`,
/// `seed` 0, `time_limit` 5 s, `out` (the report as `.json` or `.yaml`), `record` (the
/// physics run, `.json` or `.glb`), `execute` (None, or `{"mass", "mu": 0.5, "grasp_force":
/// 20}` to run the plan in physics; `True` takes those defaults). The report's poses
/// (start, goal, each step's) are `X_GO`, the object in the hand frame G.
#[pyfunction]
#[pyo3(signature = (object, start, goal, *, execute = None, **options))]
pub fn inhand_plan(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    execute: Option<&Bound<'_, PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let (path, scale, mesh) = sim_mesh(py, object)?;
    let from = grasp_arg(start, None, "start")?;
    let to = grasp_arg(goal, None, "goal")?;
    let mut defaults = InHandPlanRequest::new(path, from, to);
    defaults.scale = scale;
    let mut req: InHandPlanRequest = merged_request(py, "inhand_plan", &defaults, options)?;
    req.execute = match execute {
        None => None,
        Some(e) if e.extract::<bool>().is_ok() => e
            .extract::<bool>()?
            .then(graspkit::inhand::ExecuteOptions::default),
        Some(e) => {
            let e = e
                .cast::<PyDict>()
                .map_err(|_| input("execute: expected True, False or a dict"))?;
            let base = graspkit::inhand::ExecuteOptions::default();
            Some(merged_request(py, "execute", &base, Some(e))?)
        }
    };
    let r = released(py, || plan_on(&req, &mesh))?;
    Report::of(py, "InHandPlanReport", &r)
}

/// An object's grasp modes for belt fingers (`graspkit inhand modes`, BOP thesis §3.2.3):
/// sampled grasps grouped by the smooth surface of the object's hull under each finger,
/// between which no primitive sequence leads. Keyword arguments: `gripper` `{"name":
/// "bop"}`, `grasps` 200, `connect` 3 (plans per mode checking its grasps connect),
/// `plan_time` 2 s, `seed` 0. Each mode's `X_GO` is its first sampled grasp.
#[pyfunction]
#[pyo3(signature = (object, **options))]
pub fn inhand_modes(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let (path, scale, mesh) = sim_mesh(py, object)?;
    let mut defaults = InHandModesRequest::new(path);
    defaults.scale = scale;
    let req: InHandModesRequest = merged_request(py, "inhand_modes", &defaults, options)?;
    let r = released(py, || modes_on(&req, &mesh))?;
    Report::of(py, "InHandModesReport", &r)
}

/// The belts pull a fingertip grasp into the hand (`graspkit simulate pull-in`; gravity
/// off): `pose` is `X_OG` (4×4, `(position, quaternion_xyzw)` or a pose file) with
/// `joints` by name. Keyword arguments: `belt_speed` 0.05 m/s, `duration` 2 s, `record`
/// (a `.json` or `.glb` path), `target` (`mu` 0.8, `mass`, `density`, `collision`).
/// Reports the links touching before and after, the travel toward the palm (m) and the
/// pull-out force before and after (N).
#[pyfunction]
#[pyo3(signature = (object, gripper, pose, *, joints = None, **options))]
pub fn simulate_pull_in(
    py: Python<'_>,
    object: &Bound<'_, PyAny>,
    gripper: &Bound<'_, PyAny>,
    pose: &Bound<'_, PyAny>,
    joints: Option<BTreeMap<String, f64>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Report> {
    let g = gripper_arg(gripper)?;
    let (path, scale, mesh) = sim_mesh(py, object)?;
    let mut defaults = PullInRequest::new(path, grasp_arg(pose, joints, "pose")?);
    defaults.target.scale = scale;
    defaults.gripper = g.reference.clone();
    let req: PullInRequest = merged_request(py, "simulate_pull_in", &defaults, options)?;
    let r = released(py, || pull_in_on(&req, &mesh))?;
    Report::of(py, "PullInReport", &r)
}
