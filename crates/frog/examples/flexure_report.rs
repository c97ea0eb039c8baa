//! Prints the flexure identification of docs/frog.md: the reference model, fits to the
//! chirp without and with sensor noise, their step checks and relaxation.
//! `cargo run --release -p graspkit-frog --example flexure_report`

use graspkit_frog::signal::{decimate, ramp_and_hold, with_noise};
use graspkit_frog::{
    ChirpSpec, FitOptions, MaxwellModel, TorqueRecord, fit, relaxation, step_check,
};

fn main() {
    let reference = MaxwellModel::frog_reference();
    let spec = ChirpSpec::default();
    let fine = ChirpSpec {
        dt: spec.dt / 10.0,
        ..spec
    };
    let angle = fine.angles();
    let torque = reference.torque(fine.dt, &angle);
    let step = ramp_and_hold(45f64.to_radians(), 0.2, 500.0, spec.dt);
    for sigma in [0.0, 1e-3, 3.5e-3] {
        let record = TorqueRecord {
            dt: spec.dt,
            angle: decimate(&angle, 10),
            torque: with_noise(&decimate(&torque, 10), sigma, 11),
        };
        let start = std::time::Instant::now();
        let f = fit(&record, &FitOptions::default()).unwrap();
        let secs = start.elapsed().as_secs_f64();
        // The step as a sensor reads it (mse, as the thesis measures it) and as the
        // flexure does it (the peak: a noisy record's peak is a noise spike).
        let truth = reference.torque(spec.dt, &step);
        let measured = with_noise(&truth, sigma, 12);
        let check = step_check(&f.model, spec.dt, &step, &measured);
        let exact = step_check(&f.model, spec.dt, &step, &truth);
        println!(
            "noise σ = {sigma} N·m: fit in {secs:.2} s, {} iterations, chirp mse {:.3e}",
            f.iterations, f.mse
        );
        println!(
            "  k_inf {:.5} (reference {:.5})",
            f.model.k_inf, reference.k_inf
        );
        for b in &f.model.branches {
            println!("  k {:.5} T {:8.3} s", b.stiffness, b.time_constant);
        }
        println!(
            "  poles {:?}",
            f.model
                .poles()
                .iter()
                .map(|p| format!("{p:.4}"))
                .collect::<Vec<_>>()
        );
        println!(
            "  zeros {:?}",
            f.model
                .zeros()
                .iter()
                .map(|p| format!("{p:.4}"))
                .collect::<Vec<_>>()
        );
        println!(
            "  step to 45°, 500 s: mse {:.3e} N²m² against the noisy step, {:.3e} against the flexure; peak {:+.2} %",
            check.mse,
            exact.mse,
            100.0 * exact.peak_error
        );
        println!(
            "  relaxation 500 s after a 1.5 s ramp to 40°: {:.3} (reference {:.3})",
            relaxation(&f.model, 40f64.to_radians(), 1.5, 500.0),
            relaxation(&reference, 40f64.to_radians(), 1.5, 500.0)
        );
    }
    for b in &reference.branches {
        println!("reference k {:.5} T {:8.3} s", b.stiffness, b.time_constant);
    }
    println!("reference poles {:?}", reference.poles());
    println!("reference zeros {:?}", reference.zeros());
}
