//! The FROG gripper (thesis chapter 4): `frog_calibrate` and `frog_grasp` close its cable
//! in simulation (§4.1.2), `frog_pull` measures the holding force (§4.2.1), `frog_flexure_data` simulates the chirp torsion test and
//! `frog_flexure_fit` identifies a Generalized Maxwell model (§4.1.4), as `graspkit frog
//! calibrate`, `grasp`, `flexure-data` and `flexure-fit` do.

use crate::convert::{Report, released};
use graspkit::frog::{
    CalibrateRequest, Calibration, ChirpSpec, FitOptions, FlexureDataRequest, FlexureFitRequest,
    FrogGraspRequest, FrogPullRequest, GraspMode, MaxwellModel, TorqueRecord, calibrate,
    flexure_data, flexure_fit, grasp, pull, read_model,
};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use std::path::PathBuf;

/// The chirp torsion test on the reference flexure: `(t, angle, torque)` arrays (s, rad,
/// N·m) sampled every `dt` s over the lead-in and `duration` s, with Gaussian torque noise
/// of `noise` N·m (seeded).
#[pyfunction]
#[pyo3(signature = (*, noise = 3.5e-3, seed = 1, duration = 3600.0, dt = 0.05))]
#[allow(clippy::type_complexity)] // Three arrays, as numpy users unpack them.
pub fn frog_flexure_data<'py>(
    py: Python<'py>,
    noise: f64,
    seed: u64,
    duration: f64,
    dt: f64,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let req = FlexureDataRequest {
        chirp: ChirpSpec {
            duration,
            dt,
            ..ChirpSpec::default()
        },
        noise,
        seed,
        ..FlexureDataRequest::default()
    };
    let r = released(py, || flexure_data(&req))?;
    let t: Vec<f64> = r.times().collect();
    Ok((
        t.into_pyarray(py),
        r.angle.into_pyarray(py),
        r.torque.into_pyarray(py),
    ))
}

/// Fits a Generalized Maxwell model of `order` branches to `angle` and `torque` (1-D
/// arrays, rad and N·m, every `dt` s from a relaxed start) and checks it as the thesis
/// does; with `compare_reference` against the flexure `frog_flexure_data` simulates. The
/// report is `flexure-fit --json`'s: `model`, `poles`, `zeros`, `mse`, `relaxation`,
/// `relaxation_curve`, `soft_force_increase` (at tension margin `epsilon` N), `reference`.
#[pyfunction]
#[pyo3(signature = (angle, torque, dt, *, order = 5, compare_reference = false, epsilon = 0.1))]
pub fn frog_flexure_fit(
    py: Python<'_>,
    angle: PyReadonlyArray1<'_, f64>,
    torque: PyReadonlyArray1<'_, f64>,
    dt: f64,
    order: usize,
    compare_reference: bool,
    epsilon: f64,
) -> PyResult<Report> {
    let (angle, torque) = (angle.as_array().to_vec(), torque.as_array().to_vec());
    let req = FlexureFitRequest {
        fit: FitOptions {
            order,
            ..FitOptions::default()
        },
        reference: compare_reference.then(MaxwellModel::frog_reference),
        epsilon,
        ..FlexureFitRequest::default()
    };
    let report = released(py, || {
        let record = TorqueRecord::new(dt, angle, torque, "the arrays")?;
        flexure_fit(&record, &req)
    })?;
    Report::of(py, "FlexureFitReport", &report)
}

/// f_nc(p) from `trials` contact-free closes of FROG (`graspkit frog calibrate`): the
/// calibration as a report (position m, tension N, spread, by_orientation), written to
/// `output` (JSON, for `frog_grasp`) when given.
#[pyfunction]
#[pyo3(signature = (*, trials = 10, seed = 1, output = None))]
pub fn frog_calibrate(
    py: Python<'_>,
    trials: usize,
    seed: u64,
    output: Option<PathBuf>,
) -> PyResult<Report> {
    let req = CalibrateRequest {
        trials,
        seed,
        ..CalibrateRequest::default()
    };
    let c = released(py, || {
        let c = calibrate(&req)?;
        if let Some(p) = &output {
            c.write(p)?;
        }
        Ok(c)
    })?;
    Report::of(py, "Calibration", &c)
}

/// Closes FROG on the mesh at `object` in simulation (`graspkit frog grasp`): `mode`
/// `hard` (10 N) or `soft` (f_nc(p) + 0.3 N + `epsilon`, f_nc from the `calibration`
/// file or calibrated first); the palm `depth` m above the object's centre (None: the
/// grasp frame's); `flexure_model` a model file or "reference" for viscoelastic flexures,
/// held `hold` s after the close. The report as `frog grasp --json`: grasp_type, fingers
/// (proximal and distal forces, N), contacts, tension, max_stiffness (N/m), closed_force
/// and total_force (N, before and after the hold), trace.
#[pyfunction]
#[pyo3(signature = (object, *, mode = "hard", epsilon = 0.1, depth = None, calibration = None, flexure_model = None, hold = 0.0))]
#[allow(clippy::too_many_arguments)] // Keyword arguments, as Python users pass them.
pub fn frog_grasp(
    py: Python<'_>,
    object: PathBuf,
    mode: &str,
    epsilon: f64,
    depth: Option<f64>,
    calibration: Option<PathBuf>,
    flexure_model: Option<PathBuf>,
    hold: f64,
) -> PyResult<Report> {
    let mode = grasp_mode(mode)?;
    let report = released(py, || {
        let mut req = FrogGraspRequest::new(&object);
        req.mode = mode;
        req.epsilon = epsilon;
        req.depth = depth;
        req.calibration = calibration.as_deref().map(Calibration::read).transpose()?;
        req.flexures = flexure_model.as_deref().map(read_model).transpose()?;
        req.hold = hold;
        grasp(&req)
    })?;
    Report::of(py, "FrogGraspReport", &report)
}

fn grasp_mode(mode: &str) -> PyResult<GraspMode> {
    match mode {
        "hard" => Ok(GraspMode::Hard),
        "soft" => Ok(GraspMode::Soft),
        other => Err(crate::errors::input(format!(
            "mode must be 'hard' or 'soft', got '{other}'"
        ))),
    }
}

/// Grasps the mesh at `object` with FROG in each of `modes` and pulls it out at `speed`
/// m/s until it leaves or `max_force` N (`graspkit frog pull`); `mu` the friction, the
/// object's top `gap` m under the palm. The report as `frog pull --json`: pulls (mode,
/// grasp_type, grip_force N, peak N, peak_at m, end, samples of extension m and force N).
#[pyfunction]
#[pyo3(signature = (object, *, modes = vec!["hard".to_string(), "soft".to_string()], speed = 1.0e-3, max_force = 250.0, mu = 0.8, gap = 0.005, epsilon = 0.1, calibration = None))]
#[allow(clippy::too_many_arguments)] // Keyword arguments, as Python users pass them.
pub fn frog_pull(
    py: Python<'_>,
    object: PathBuf,
    modes: Vec<String>,
    speed: f64,
    max_force: f64,
    mu: f64,
    gap: f64,
    epsilon: f64,
    calibration: Option<PathBuf>,
) -> PyResult<Report> {
    let modes = modes
        .iter()
        .map(|m| grasp_mode(m))
        .collect::<PyResult<Vec<_>>>()?;
    let report = released(py, || {
        let mut req = FrogPullRequest::new(&object);
        req.modes = modes;
        req.speed = speed;
        req.max_force = max_force;
        req.gap = gap;
        req.grasp.object.mu = mu;
        req.grasp.epsilon = epsilon;
        req.grasp.calibration = calibration.as_deref().map(Calibration::read).transpose()?;
        pull(&req)
    })?;
    Report::of(py, "FrogPullReport", &report)
}
