//! The flexure characterisation of §4.1.4: torsion-test data from a viscoelastic
//! reference flexure (`graspkit frog flexure-data`), and a Generalized Maxwell model
//! identified from such a record with the thesis's checks (`graspkit frog flexure-fit`): a
//! step to 45° over 500 s, the relaxation after a ramp to 40°, and the soft grasp's force
//! increase it implies.

use crate::error::{Error, ErrorKind, Result, read_text, write_file};
use graspkit_frog::signal::{decimate, ramp_and_hold, with_noise};
use graspkit_frog::{
    ChirpSpec, Fit, FitOptions, MaxwellModel, StepCheck, TorqueRecord, relaxation,
    relaxation_curve, step_check,
};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// `graspkit frog flexure-data`: a torsion test of a flexure.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FlexureDataRequest {
    pub chirp: ChirpSpec,
    /// The flexure (default: [`MaxwellModel::frog_reference`]).
    pub model: MaxwellModel,
    /// Torque sensor noise, standard deviation, N·m.
    pub noise: f64,
    pub seed: u64,
}

impl Default for FlexureDataRequest {
    /// The thesis's chirp on the reference flexure, with 3.5 mN·m of noise (the RMS error
    /// the thesis's step check reports, MSE 1.2·10⁻⁵ N²m²).
    fn default() -> Self {
        FlexureDataRequest {
            chirp: ChirpSpec::default(),
            model: MaxwellModel::frog_reference(),
            noise: 3.5e-3,
            seed: 1,
        }
    }
}

/// The flexure simulated ten times finer than `chirp.dt` and read every `chirp.dt`, plus
/// the sensor noise.
pub fn flexure_data(req: &FlexureDataRequest) -> Result<TorqueRecord> {
    let c = &req.chirp;
    let positive = [c.dt, c.duration, c.lead_in, c.f_start, c.f_end];
    if positive.iter().any(|v| !(v.is_finite() && *v > 0.0)) || c.duration / c.dt > 4e6 {
        return Err(Error::bad_input(
            "chirp: dt, duration, lead-in and frequencies must be positive, at most 4,000,000 samples",
        ));
    }
    if !(req.noise.is_finite() && req.noise >= 0.0) {
        return Err(Error::bad_input(
            "noise must be a non-negative number (N·m)",
        ));
    }
    let fine = ChirpSpec {
        dt: c.dt / 10.0,
        ..*c
    };
    let angle = fine.angles();
    let torque = req.model.torque(fine.dt, &angle);
    Ok(TorqueRecord {
        dt: c.dt,
        angle: decimate(&angle, 10),
        torque: with_noise(&decimate(&torque, 10), req.noise, req.seed),
    })
}

/// Writes a record as CSV `t,angle,torque`, atomically.
pub fn write_record(record: &TorqueRecord, path: &Path) -> Result<()> {
    write_file(path, record.to_csv().as_bytes())
}

/// Writes a model as JSON, atomically.
pub fn write_model(model: &MaxwellModel, path: &Path) -> Result<()> {
    let text =
        serde_json::to_vec_pretty(model).map_err(|e| Error::from_source(ErrorKind::Internal, e))?;
    write_file(path, &text)
}

/// Reads a flexure model written by [`write_model`] (`frog flexure-fit --model-out`), or
/// `reference` for [`MaxwellModel::frog_reference`]; errors name the file.
pub fn read_model(path: &Path) -> Result<MaxwellModel> {
    if path == Path::new("reference") {
        return Ok(MaxwellModel::frog_reference());
    }
    let model: MaxwellModel = serde_json::from_str(&read_text(path)?)
        .map_err(|e| Error::bad_input(format!("{}: not a flexure model: {e}", path.display())))?;
    super::calibrate::viscoelastic(Some(&model))
        .map_err(|e| Error::bad_input(format!("{}: {e}", path.display())))?;
    if model.branches.len() > MAX_BRANCHES {
        return Err(Error::bad_input(format!(
            "{}: {} branches, at most {MAX_BRANCHES}",
            path.display(),
            model.branches.len()
        )));
    }
    Ok(model)
}

/// Most Maxwell branches a model file may have (the fit's own limit is 12).
const MAX_BRANCHES: usize = 64;

/// Reads a CSV record; errors name the file and line.
pub fn read_record(path: &Path) -> Result<TorqueRecord> {
    Ok(TorqueRecord::from_csv(
        &read_text(path)?,
        &path.display().to_string(),
    )?)
}

/// `graspkit frog flexure-fit`: identify a model and check it as the thesis does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FlexureFitRequest {
    pub fit: FitOptions,
    /// Compare with this model (the flexure that made simulated data): poles, zeros, the
    /// step and the relaxation.
    pub reference: Option<MaxwellModel>,
    /// Soft grasp mode's tension margin ε (N) for the force-increase estimate.
    pub epsilon: f64,
    /// Where the proximal link touches the object, m from its flexure (the middle of the
    /// built-in FROG's 38 mm proximal link).
    pub contact_distance: f64,
}

impl Default for FlexureFitRequest {
    fn default() -> Self {
        FlexureFitRequest {
            fit: FitOptions::default(),
            reference: None,
            epsilon: 0.1,
            contact_distance: 0.019,
        }
    }
}

/// A model against the reference that made the data.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReferenceComparison {
    pub poles: Vec<f64>,
    pub zeros: Vec<f64>,
    /// Largest relative error of a fitted pole / zero (sorted, matched in order); None
    /// when the fit kept fewer branches than the reference has.
    pub pole_error: Option<f64>,
    pub zero_error: Option<f64>,
    /// The fitted model's step to 45° against the reference's (noise-free).
    pub step: StepCheck,
    pub relaxation: f64,
}

/// The fit and the thesis's checks of it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FlexureFitReport {
    pub samples: usize,
    pub model: MaxwellModel,
    /// 1/s, fastest first.
    pub poles: Vec<f64>,
    pub zeros: Vec<f64>,
    /// Mean squared torque error on the record, N²m².
    pub mse: f64,
    pub iterations: usize,
    /// Torque 500 s after a 1.5 s ramp to 40° over the torque at the ramp's end.
    pub relaxation: f64,
    /// (s after the ramp, that ratio), every 25 s.
    pub relaxation_curve: Vec<(f64, f64)>,
    /// Soft mode's contact force after 500 s over its start, minus 1: the flexure's
    /// relaxed torque handed to a proximal mid-link contact whose force starts at 4.7 ε
    /// (§4.1.2); the thesis: +120 % at ε = 0.1 N.
    pub soft_force_increase: f64,
    pub reference: Option<ReferenceComparison>,
}

const RAMP: f64 = 1.5;
const HOLD: f64 = 500.0;

fn worst_relative(a: &[f64], b: &[f64]) -> Option<f64> {
    (a.len() == b.len()).then(|| {
        a.iter()
            .zip(b)
            .map(|(x, y)| ((x - y) / y).abs())
            .fold(0.0, f64::max)
    })
}

/// Fits `record` and checks the model.
pub fn flexure_fit(record: &TorqueRecord, req: &FlexureFitRequest) -> Result<FlexureFitReport> {
    if !(req.epsilon.is_finite() && req.epsilon > 0.0) {
        return Err(Error::bad_input("epsilon must be a positive tension (N)"));
    }
    if !(req.contact_distance.is_finite() && req.contact_distance > 0.0) {
        return Err(Error::bad_input("contact distance must be positive (m)"));
    }
    let Fit {
        model,
        mse,
        iterations,
    } = graspkit_frog::fit(record, &req.fit)?;
    let forty = 40f64.to_radians();
    let curve_dt = 0.05;
    let (at_ramp_end, relaxation_curve) = relaxation_curve(&model, forty, RAMP, HOLD, 25.0);
    let relaxed_to = relaxation_curve.last().map_or(1.0, |p| p.1);
    // The torque the proximal flexure gives up over the hold, N·m.
    let relaxed = at_ramp_end * (1.0 - relaxed_to);
    let reference = req.reference.as_ref().map(|r| {
        let step = ramp_and_hold(45f64.to_radians(), 0.2, HOLD, curve_dt);
        ReferenceComparison {
            poles: r.poles(),
            zeros: r.zeros(),
            pole_error: worst_relative(&model.poles(), &r.poles()),
            zero_error: worst_relative(&model.zeros(), &r.zeros()),
            step: step_check(&model, curve_dt, &step, &r.torque(curve_dt, &step)),
            relaxation: relaxation(r, forty, RAMP, HOLD),
        }
    });
    Ok(FlexureFitReport {
        samples: record.angle.len(),
        poles: model.poles(),
        zeros: model.zeros(),
        relaxation: relaxed_to,
        relaxation_curve,
        soft_force_increase: relaxed / req.contact_distance / (4.7 * req.epsilon),
        model,
        mse,
        iterations,
        reference,
    })
}
