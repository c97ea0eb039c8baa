//! FROG's calibration (thesis §4.1.2): f_nc(p), the cable tension that keeps the hand
//! closing with nothing in it, measured by contact-free closes in simulation (`graspkit
//! frog calibrate`); soft mode caps the tension at f_nc(p) + c + ε.
//!
//! Frames: O the object's mesh frame, gravity along −z of O; the calibrating hand points
//! down (fingers along −z of O), each trial tilted a little. SI units.

use crate::error::{Error, ErrorKind, Result, read_text, write_file};
use crate::gripper::{GripperRef, resolve_gripper};
use graspkit_frog::MaxwellModel;
use graspkit_gripper::Gripper;
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{
    CableCloseOptions, CableCloseOutcome, CableSample, TensionLimit, cable_close, interpolate,
};
use graspkit_simulation::viscoelastic::Viscoelastic;
use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The thesis's spool speed in both modes, rad/s.
pub const SPOOL_SPEED: f64 = 3.1;
/// The calibration file's format.
pub const CALIBRATION_FORMAT: &str = "graspkit.frog-calibration/1";

/// `graspkit frog calibrate`: f_nc(p), the tension that keeps the hand closing with no
/// contact, from repeated contact-free closes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CalibrateRequest {
    pub gripper: GripperRef,
    /// Closes averaged.
    pub trials: usize,
    /// Each trial's hand points down tilted by up to this much (degrees, a random axis):
    /// a wrist is never placed exactly twice alike.
    pub tilt_deg: f64,
    /// Tension sensor noise (standard deviation), N: the motor's current sense.
    pub noise: f64,
    pub seed: u64,
    /// rad/s.
    pub spool_speed: f64,
    /// Longest close, s.
    pub duration: f64,
    /// Viscoelastic flexures of this model's shape (None: linear springs).
    #[serde(default)]
    pub flexures: Option<MaxwellModel>,
}

impl Default for CalibrateRequest {
    fn default() -> Self {
        CalibrateRequest {
            gripper: GripperRef::named("frog"),
            trials: 10,
            tilt_deg: 5.0,
            noise: 0.02,
            seed: 1,
            spool_speed: SPOOL_SPEED,
            duration: 30.0,
            flexures: None,
        }
    }
}

/// A calibration: f_nc on a grid of cable positions (file `graspkit.frog-calibration/1`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    pub format: String,
    /// The gripper calibrated (its name).
    pub gripper: String,
    /// rad/s.
    pub spool_speed: f64,
    /// Cable positions, m, increasing.
    pub position: Vec<f64>,
    /// Mean tension of the trials at each position, N.
    pub tension: Vec<f64>,
    pub trials: usize,
    /// Largest spread of the trials, their standard deviation over the mean, over the
    /// positions where the mean is at least 0.1 N.
    pub spread: f64,
    /// The same where the mean is at least soft mode's offset c (0.3 N), the tensions soft
    /// grasps work at: below, the sensor noise dominates.
    pub spread_above_offset: f64,
    /// Largest (max − min) / mean of the trials where the mean is at least 0.1 N.
    pub range: f64,
    /// The tension of closes with the hand pointing down, sideways and up, N, on the same
    /// grid: what the offset c must cover.
    pub by_orientation: Vec<OrientationCurve>,
}

/// f_nc in one orientation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrientationCurve {
    /// `down`, `sideways` or `up` (the fingers' direction).
    pub fingers: String,
    pub tension: Vec<f64>,
    /// Largest |this − the calibration| over the grid, N.
    pub largest_difference: f64,
}

impl Calibration {
    /// f_nc(p), N.
    pub fn at(&self, p: f64) -> f64 {
        interpolate(&self.position, &self.tension, p)
    }

    /// Reads a calibration file; errors name it.
    pub fn read(path: &Path) -> Result<Calibration> {
        let text = read_text(path)?;
        let c: Calibration = serde_json::from_str(&text)
            .map_err(|e| Error::bad_input(format!("{}: {e}", path.display())))?;
        c.check()
            .map_err(|m| Error::bad_input(format!("{}: {m}", path.display())))?;
        Ok(c)
    }

    /// Writes it as JSON, atomically.
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_vec_pretty(self)
            .map_err(|e| Error::from_source(ErrorKind::Internal, e))?;
        write_file(path, &text)
    }

    fn check(&self) -> std::result::Result<(), String> {
        if self.format != CALIBRATION_FORMAT {
            return Err(format!(
                "format is '{}', expected '{CALIBRATION_FORMAT}'",
                self.format
            ));
        }
        if self.position.len() != self.tension.len() || self.position.len() < 2 {
            return Err("position and tension need the same length, at least 2".into());
        }
        let finite = self
            .position
            .iter()
            .chain(&self.tension)
            .all(|v| v.is_finite());
        let increasing = self.position.windows(2).all(|w| w[1] > w[0]);
        if !(finite && increasing) {
            return Err("positions must increase and every value be finite".into());
        }
        Ok(())
    }
}

/// Positions between calibration grid points, m.
const GRID: f64 = 0.001;

/// The hand over `centre` (O) approaching along −z of O, the palm `depth` m above it,
/// tilted by `tilt` (axis-angle, rad) about the palm: `X_OG`.
pub(crate) fn from_above(g: &Gripper, centre: Vec3, depth: f64, tilt: Vec3) -> Pose {
    let down = Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI);
    let X_OE = Pose::from_parts(
        centre + Vec3::new(0.0, 0.0, depth),
        Rotation::from_scaled_axis(tilt) * down,
    );
    X_OE * g.X_EG()
}

/// Density of FROG's fingers, kg/m³: Carbon EPU 40, the thesis's finger material (its
/// datasheet gives 1.02 g/cm³); the simulator weighs each link's collision volume.
pub const FINGER_DENSITY: f64 = 1020.0;

/// The simulator's shape of a flexure model (None: linear flexures).
pub(crate) fn viscoelastic(model: Option<&MaxwellModel>) -> Result<Option<Viscoelastic>> {
    model
        .map(|m| {
            let branches: Vec<(f64, f64)> = m
                .branches
                .iter()
                .map(|b| (b.stiffness, b.time_constant))
                .collect();
            Viscoelastic::normalised(m.k_inf, &branches).ok_or_else(|| {
                Error::bad_input(
                    "flexure model: stiffnesses must be finite and not negative, time constants positive, the sum positive",
                )
            })
        })
        .transpose()
}

/// The cable closes' options for FROG's fingers.
pub(crate) fn close_options() -> CableCloseOptions {
    let mut o = CableCloseOptions::default();
    o.settings.link_density = FINGER_DENSITY;
    o
}

/// A contact-free close of `g` with the fingers pointing along `tilt` from down.
fn free_close(
    g: &Gripper,
    body: &SimObject,
    tilt: Vec3,
    req: &CalibrateRequest,
) -> Result<CableCloseOutcome> {
    let options = CableCloseOptions {
        spool_speed: req.spool_speed,
        duration: req.duration,
        limit: TensionLimit::Constant(g.tendon().map_or(0.0, |t| t.max_tension)),
        with_object: false,
        viscoelastic: viscoelastic(req.flexures.as_ref())?,
        ..close_options()
    };
    let X_OG = from_above(g, Vec3::ZERO, 0.5, tilt);
    cable_close(g, body, &X_OG, &options).map_err(Error::from)
}

/// Cable travel the calibration averages the measured tension over, m (the motor's
/// current sense is noisy; f_nc changes little over 5 mm).
const SMOOTHING: f64 = 0.005;

/// The tension of `samples` (plus `noise`) at each `grid` position: the mean of the
/// samples within ±[`SMOOTHING`]/2 of it, N.
fn on_grid(samples: &[CableSample], noise: &[f64], grid: &[f64]) -> Vec<f64> {
    let (mut lo, mut hi) = (0, 0);
    grid.iter()
        .map(|&x| {
            while lo < samples.len() && samples[lo].position < x - SMOOTHING / 2.0 {
                lo += 1;
            }
            hi = hi.max(lo);
            while hi < samples.len() && samples[hi].position <= x + SMOOTHING / 2.0 {
                hi += 1;
            }
            let n = (hi - lo).max(1) as f64;
            (lo..hi).map(|i| samples[i].tension + noise[i]).sum::<f64>() / n
        })
        .collect()
}

/// `graspkit frog calibrate`.
pub fn calibrate(req: &CalibrateRequest) -> Result<Calibration> {
    if !(1..=100).contains(&req.trials) {
        return Err(Error::bad_input("trials must be 1..100"));
    }
    let finite = [req.tilt_deg, req.noise, req.spool_speed, req.duration];
    if !(finite.iter().all(|v| v.is_finite() && *v >= 0.0) && req.spool_speed > 0.0) {
        return Err(Error::bad_input(
            "tilt, noise and duration must be finite and not negative, the spool speed positive",
        ));
    }
    let g = resolve_gripper(&req.gripper)?;
    let body = far_object()?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(req.seed);
    let tilts: Vec<Vec3> = (0..req.trials)
        .map(|_| {
            let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let t: f64 = rng.random_range(0.0..=1.0) * req.tilt_deg.to_radians();
            Vec3::new(a.cos(), a.sin(), 0.0) * t
        })
        .collect();
    use rayon::prelude::*;
    let closes: Vec<CableCloseOutcome> = tilts
        .par_iter()
        .map(|t| free_close(&g, &body, *t, req))
        .collect::<Result<_>>()?;
    let end = closes
        .iter()
        .map(|c| c.samples.last().map_or(0.0, |s| s.position))
        .fold(f64::INFINITY, f64::min);
    let grid: Vec<f64> = (0..=(end / GRID).floor() as usize)
        .map(|i| i as f64 * GRID)
        .collect();
    let curves: Vec<Vec<f64>> = closes
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let tension: Vec<f64> = c.samples.iter().map(|s| s.tension).collect();
            let noise = graspkit_frog::signal::with_noise(
                &vec![0.0; tension.len()],
                req.noise,
                req.seed + 1 + i as u64,
            );
            on_grid(&c.samples, &noise, &grid)
        })
        .collect();
    let mean: Vec<f64> = (0..grid.len())
        .map(|k| curves.iter().map(|c| c[k]).sum::<f64>() / curves.len() as f64)
        .collect();
    let measured: Vec<usize> = (0..grid.len()).filter(|&k| mean[k] >= 0.1).collect();
    let n = curves.len() as f64;
    let cv = |k: usize| {
        let var = curves.iter().map(|c| (c[k] - mean[k]).powi(2)).sum::<f64>() / n;
        var.sqrt() / mean[k]
    };
    let spread = measured.iter().map(|&k| cv(k)).fold(0.0, f64::max);
    let spread_above_offset = measured
        .iter()
        .filter(|&&k| mean[k] >= crate::frog::SOFT_OFFSET)
        .map(|&k| cv(k))
        .fold(0.0, f64::max);
    let range = measured
        .iter()
        .map(|&k| {
            let (lo, hi) = curves
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                    (lo.min(c[k]), hi.max(c[k]))
                });
            (hi - lo) / mean[k]
        })
        .fold(0.0, f64::max);
    let by_orientation = orientation_curves(&g, &body, req, &grid, &mean)?;
    Ok(Calibration {
        format: CALIBRATION_FORMAT.into(),
        gripper: g.name().to_string(),
        spool_speed: req.spool_speed,
        position: grid,
        tension: mean,
        trials: req.trials,
        spread,
        spread_above_offset,
        range,
        by_orientation,
    })
}

/// Contact-free closes with the fingers down, sideways and up, on `grid`.
fn orientation_curves(
    g: &Gripper,
    body: &SimObject,
    req: &CalibrateRequest,
    grid: &[f64],
    mean: &[f64],
) -> Result<Vec<OrientationCurve>> {
    use std::f64::consts::{FRAC_PI_2, PI};
    [("down", 0.0), ("sideways", FRAC_PI_2), ("up", PI)]
        .into_iter()
        .map(|(name, angle)| {
            let c = free_close(g, body, Vec3::new(angle, 0.0, 0.0), req)?;
            let tension = on_grid(&c.samples, &vec![0.0; c.samples.len()], grid);
            let largest_difference = tension
                .iter()
                .zip(mean)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            Ok(OrientationCurve {
                fingers: name.into(),
                tension,
                largest_difference,
            })
        })
        .collect()
}

/// A stand-in object for contact-free closes (the hand closes 10 m from it).
pub(crate) fn far_object() -> Result<SimObject> {
    let mesh = graspkit_geometry::shapes::cuboid(Vec3::splat(0.01));
    SimObject::new(&mesh, Some(0.01), 1000.0, 8).map_err(Error::from)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_crate_and_the_simulator_hold_the_same_reference_flexure() {
        // The simulator's tests use its own copy; the app converts frog's model.
        let converted = viscoelastic(Some(&MaxwellModel::frog_reference())).unwrap();
        assert_eq!(converted, Some(Viscoelastic::frog_reference()));
    }
}
