//! What the thesis checks a fitted flexure model against (§4.1.4): a step response
//! (mean squared error and the peak's error) and the relaxation after a ramp.

use crate::MaxwellModel;
use crate::signal::ramp_and_hold;
use serde::Serialize;

/// A model's step response against a measured one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepCheck {
    /// Mean squared torque error, N²·m² (the thesis: 1.2·10⁻⁵ over 500 s).
    pub mse: f64,
    /// The model's peak over the measured peak, minus 1 (the thesis: +7.5 %).
    pub peak_error: f64,
}

/// Compares `model`'s response to `angle` (every `dt` s) with `measured` torques.
pub fn step_check(model: &MaxwellModel, dt: f64, angle: &[f64], measured: &[f64]) -> StepCheck {
    let predicted = model.torque(dt, angle);
    let n = predicted.len().min(measured.len()).max(1);
    let mse = predicted
        .iter()
        .zip(measured)
        .map(|(p, m)| (p - m).powi(2))
        .sum::<f64>()
        / n as f64;
    let peak = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    StepCheck {
        mse,
        peak_error: peak(&predicted) / peak(measured) - 1.0,
    }
}

/// The torque `hold` s after a ramp from 0 to `angle` (rad) over `ramp` s, over the torque
/// at the ramp's end (the thesis: ≈ 0.6 after 500 s at 40°).
pub fn relaxation(model: &MaxwellModel, angle: f64, ramp: f64, hold: f64) -> f64 {
    relaxation_curve(model, angle, ramp, hold, hold)
        .1
        .last()
        .map_or(1.0, |p| p.1)
}

/// The torque at the ramp's end (N·m) and that ratio every `every` s of the hold, from 0
/// to `hold`.
pub fn relaxation_curve(
    model: &MaxwellModel,
    angle: f64,
    ramp: f64,
    hold: f64,
    every: f64,
) -> (f64, Vec<(f64, f64)>) {
    let dt = (ramp / 100.0).min(0.05);
    let t = model.torque(dt, &ramp_and_hold(angle, ramp, ramp + hold, dt));
    let end = (ramp / dt).round() as usize;
    let steps = (hold / every).round() as usize;
    let curve = (0..=steps)
        .map(|i| {
            let s = every * i as f64;
            let k = (end + (s / dt).round() as usize).min(t.len() - 1);
            (s, t[k] / t[end])
        })
        .collect();
    (t[end], curve)
}
