//! The flexure fit recovers the model that made the data: poles and zeros within 10 % on
//! noise-free chirp data simulated ten times finer than it is sampled, and with sensor
//! noise a step response and relaxation that match the reference's.

use graspkit_frog::signal::{decimate, ramp_and_hold, with_noise};
use graspkit_frog::{
    ChirpSpec, FitOptions, MaxwellModel, TorqueRecord, fit, relaxation, step_check,
};

/// The default chirp through `model`, simulated at dt/10 and read every dt, with noise.
fn chirp_record(model: &MaxwellModel, sigma: f64, seed: u64) -> TorqueRecord {
    let spec = ChirpSpec::default();
    let fine = ChirpSpec {
        dt: spec.dt / 10.0,
        ..spec
    };
    let angle = fine.angles();
    let torque = model.torque(fine.dt, &angle);
    TorqueRecord {
        dt: spec.dt,
        angle: decimate(&angle, 10),
        torque: with_noise(&decimate(&torque, 10), sigma, seed),
    }
}

fn worst_relative(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn noise_free_chirp_data_give_back_the_poles_and_zeros() {
    let reference = MaxwellModel::frog_reference();
    let f = fit(&chirp_record(&reference, 0.0, 0), &FitOptions::default()).unwrap();
    let (dp, dz) = (
        worst_relative(&f.model.poles(), &reference.poles()),
        worst_relative(&f.model.zeros(), &reference.zeros()),
    );
    assert!(
        dp < 0.10 && dz < 0.10,
        "poles off by {dp:.3}, zeros by {dz:.3}: {:?}",
        f.model
    );
    assert!((f.model.k_inf - reference.k_inf).abs() < 0.05 * reference.k_inf);
    assert!(f.mse < 1e-10, "mse {}", f.mse);
}

#[test]
fn with_sensor_noise_the_step_and_the_relaxation_match_the_reference() {
    let reference = MaxwellModel::frog_reference();
    let sigma = 1e-3;
    let f = fit(&chirp_record(&reference, sigma, 11), &FitOptions::default()).unwrap();
    // The residual is the noise.
    assert!(
        (f.mse / (sigma * sigma) - 1.0).abs() < 0.05,
        "mse {} vs σ² {}",
        f.mse,
        sigma * sigma
    );
    // A step to 45° over 0.2 s held for 500 s (the thesis's check).
    let dt = 0.05;
    let step = ramp_and_hold(45f64.to_radians(), 0.2, 500.0, dt);
    let (a, b) = (f.model.torque(dt, &step), reference.torque(dt, &step));
    let mse = a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64;
    // Below the sensor noise: the fit learnt the flexure, not the noise.
    assert!(mse < 0.5 * sigma * sigma, "step mse {mse} N²m²");
    let check = step_check(&f.model, dt, &step, &b);
    assert!(
        check.peak_error.abs() < 0.05,
        "peak off by {}",
        check.peak_error
    );
    // Relaxation 500 s after a 1.5 s ramp to 40°: the thesis's ≈ 60 %.
    let forty = 40f64.to_radians();
    let (fitted, truth) = (
        relaxation(&f.model, forty, 1.5, 500.0),
        relaxation(&reference, forty, 1.5, 500.0),
    );
    assert!((fitted - truth).abs() < 0.03, "{fitted} vs {truth}");
    assert!(
        (truth - 0.60).abs() < 0.05,
        "the reference relaxes to {truth}"
    );
    // Every stiffness of a passive flexure is non-negative, every time constant positive.
    assert!(f.model.k_inf >= 0.0);
    assert!(
        f.model
            .branches
            .iter()
            .all(|b| b.stiffness >= 0.0 && b.time_constant > 0.0)
    );
}

proptest::proptest! {
    /// The model is linear and starts relaxed: scaling the angle history scales the
    /// torque, and two histories' responses add.
    #[test]
    fn the_response_is_linear(a in -3.0..3.0f64, w in 0.01..2.0f64, k in 0.0..0.1f64, tau in 0.05..50.0f64) {
        let m = MaxwellModel { k_inf: k, branches: vec![graspkit_frog::Branch { stiffness: 0.02, time_constant: tau }] };
        let x: Vec<f64> = (0..400).map(|i| (w * i as f64 * 0.05).sin()).collect();
        let y: Vec<f64> = (0..400).map(|i| 0.3 * (i as f64 * 0.05).min(5.0)).collect();
        let sum: Vec<f64> = x.iter().zip(&y).map(|(p, q)| a * p + q).collect();
        let (tx, ty, ts) = (m.torque(0.05, &x), m.torque(0.05, &y), m.torque(0.05, &sum));
        for i in 0..400 {
            proptest::prop_assert!((ts[i] - (a * tx[i] + ty[i])).abs() < 1e-12);
        }
    }
}
