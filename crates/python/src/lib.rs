//! graspkit for Python: the `graspkit._graspkit` extension module under the `graspkit`
//! package (python/graspkit). Each function converts its Python arguments (numpy arrays,
//! 4×4 poses, paths), calls the `graspkit` crate's use case — the same the CLI and the
//! HTTP service call — with the GIL released, and returns its report. No logic of its own.

mod convert;
mod db;
mod design;
mod errors;
mod frog;
mod grasps;
mod gripper;
mod inhand;
mod mesh;
mod quality;
mod trajectory;
mod usecases;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use usecases::PlanArgs;

/// Plans grasps; see `usecases::run_plan` (and the stub's docstring) for the arguments.
#[pyfunction]
#[pyo3(signature = (object, gripper, *, planner = None, grasps = None, seed = None,
    max_restarts = None, time_limit = None, mu = None, edges = None, min_epsilon = None,
    rank = None, contacts = None, keep_all = false, validate = false, config = None, settings = None,
    threads = None, progress = None))]
#[allow(clippy::too_many_arguments)] // Python keyword arguments, each a launch-file key.
fn plan(
    py: Python<'_>,
    object: &mesh::PyMesh,
    gripper: &Bound<'_, PyAny>,
    planner: Option<String>,
    grasps: Option<usize>,
    seed: Option<u64>,
    max_restarts: Option<u64>,
    time_limit: Option<f64>,
    mu: Option<f64>,
    edges: Option<usize>,
    min_epsilon: Option<f64>,
    rank: Option<String>,
    contacts: Option<String>,
    keep_all: bool,
    validate: bool,
    config: Option<PathBuf>,
    settings: Option<&Bound<'_, PyDict>>,
    threads: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<usecases::PlanResult> {
    let args = PlanArgs {
        config,
        planner,
        grasps,
        seed,
        max_restarts,
        time_limit,
        mu,
        edges,
        min_epsilon,
        rank,
        contacts,
        keep_all,
        validate,
    };
    usecases::run_plan(py, object, gripper, &args, settings, threads, progress)
}

#[pymodule]
fn _graspkit(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<convert::Report>()?;
    m.add_class::<mesh::PyMesh>()?;
    m.add_class::<gripper::PyGripper>()?;
    m.add_class::<grasps::PyGraspFile>()?;
    m.add_class::<usecases::PlanResult>()?;
    m.add_class::<quality::QualityBatch>()?;
    m.add_class::<db::PyGraspDb>()?;
    m.add_class::<db::Selector>()?;
    m.add_class::<trajectory::PyTrajectory>()?;
    m.add_function(wrap_pyfunction!(quality::quality, m)?)?;
    m.add_function(wrap_pyfunction!(quality::quality_batch, m)?)?;
    m.add_function(wrap_pyfunction!(usecases::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(usecases::simulate_lift, m)?)?;
    m.add_function(wrap_pyfunction!(design::design, m)?)?;
    m.add_function(wrap_pyfunction!(inhand::inhand_primitive, m)?)?;
    m.add_function(wrap_pyfunction!(inhand::inhand_capability, m)?)?;
    m.add_function(wrap_pyfunction!(inhand::inhand_plan, m)?)?;
    m.add_function(wrap_pyfunction!(inhand::inhand_modes, m)?)?;
    m.add_function(wrap_pyfunction!(inhand::simulate_pull_in, m)?)?;
    m.add_function(wrap_pyfunction!(frog::frog_calibrate, m)?)?;
    m.add_function(wrap_pyfunction!(frog::frog_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(frog::frog_pull, m)?)?;
    m.add_function(wrap_pyfunction!(frog::frog_flexure_data, m)?)?;
    m.add_function(wrap_pyfunction!(frog::frog_flexure_fit, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
