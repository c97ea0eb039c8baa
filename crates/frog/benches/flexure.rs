//! The flexure model's hot paths: the torque response of a one-hour chirp (72,000 samples)
//! and its 5-branch fit.

use graspkit_frog::{ChirpSpec, FitOptions, MaxwellModel, TorqueRecord, fit};

fn main() {
    divan::main();
}

fn chirp() -> TorqueRecord {
    let spec = ChirpSpec::default();
    let angle = spec.angles();
    let torque = MaxwellModel::frog_reference().torque(spec.dt, &angle);
    TorqueRecord {
        dt: spec.dt,
        angle,
        torque,
    }
}

#[divan::bench]
fn response_of_a_one_hour_chirp(b: divan::Bencher) {
    let spec = ChirpSpec::default();
    let angle = spec.angles();
    let m = MaxwellModel::frog_reference();
    b.bench(|| m.torque(spec.dt, divan::black_box(&angle)));
}

#[divan::bench(sample_count = 3)]
fn fit_five_branches_to_a_one_hour_chirp(b: divan::Bencher) {
    let r = chirp();
    b.bench(|| fit(divan::black_box(&r), &FitOptions::default()).unwrap());
}
