//! The FROG flexure (thesis chapter 4, §4.1.4): `frog_flexure_data` simulates the
//! chirp torsion test and `frog_flexure_fit` identifies a Generalized Maxwell model, as
//! `graspkit frog flexure-data` and `flexure-fit` do.

use crate::convert::{Report, released};
use graspkit::frog::{
    ChirpSpec, FitOptions, FlexureDataRequest, FlexureFitRequest, MaxwellModel, TorqueRecord,
    flexure_data, flexure_fit,
};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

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
