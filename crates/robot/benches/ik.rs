//! Inverse kinematics: `cargo bench -p graspkit-robot --bench ik`.

use graspkit_robot::ur::UR10;
use graspkit_robot::*;
use rand::{Rng, SeedableRng};

fn main() {
    divan::main();
}

/// Panda targets from forward kinematics of random in-limit configurations.
fn targets(n: usize) -> Vec<graspkit_spatial::Pose> {
    let p = panda();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    (0..n)
        .map(|_| {
            let q: Vec<f64> = p
                .joints
                .iter()
                .map(|j| rng.random_range(j.lower..=j.upper))
                .collect();
            p.fk(&q)
        })
        .collect()
}

#[divan::bench]
fn panda_ik_random_target(bencher: divan::Bencher) {
    let p = panda();
    let ts = targets(256);
    let mut i = 0;
    bencher.bench_local(|| {
        i = (i + 1) % ts.len();
        solve(
            &p,
            &ts[i],
            None,
            &IkOptions {
                seed: i as u64,
                ..Default::default()
            },
        )
        .is_some()
    });
}

#[divan::bench]
fn panda_fk_and_jacobian(bencher: divan::Bencher) {
    let p = panda();
    let q = [0.1, 0.2, 0.3, -1.5, 0.2, 1.7, 0.4];
    bencher.bench_local(|| p.fk_and_jacobian(divan::black_box(&q)).0);
}

#[divan::bench]
fn ur10_closed_form_all_solutions(bencher: divan::Bencher) {
    let target = UR10.fk(&[0.3, -1.1, 1.4, -0.9, 1.2, 0.5]);
    bencher.bench_local(|| UR10.ik(divan::black_box(&target)).len());
}
