//! The IK acceptance figures: `cargo run --release -p graspkit-robot --example ik_report`.
//! 10,000 Panda targets from forward kinematics of random in-limit configurations; UR10
//! closed-form solutions checked by forward kinematics.

use graspkit_robot::ur::UR10;
use graspkit_robot::*;
use rand::{Rng, SeedableRng};

fn err(a: &graspkit_spatial::Pose, b: &graspkit_spatial::Pose) -> (f64, f64) {
    pose_distance(a, b)
}

fn main() {
    let p = panda();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2026);
    let n = 10_000;
    let (mut ok, mut worst_p, mut worst_r, mut attempts) = (0, 0.0f64, 0.0f64, 0usize);
    let t = std::time::Instant::now();
    for i in 0..n {
        let q: Vec<f64> = p
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        let target = p.fk(&q);
        if let Some(s) = solve(
            &p,
            &target,
            None,
            &IkOptions {
                seed: i,
                ..Default::default()
            },
        ) {
            let (dp, dr) = err(&p.fk(&s.q), &target);
            assert!(p.within_limits(&s.q, 0.0));
            worst_p = worst_p.max(dp);
            worst_r = worst_r.max(dr);
            attempts += s.attempts;
            ok += 1;
        }
    }
    let secs = t.elapsed().as_secs_f64();
    println!(
        "Panda IK: {ok}/{n} solved ({:.2} %), worst position error {worst_p:.2e} m, worst rotation error {worst_r:.2e} rad, {:.2} attempts on average, {:.1} µs per target",
        100.0 * ok as f64 / n as f64,
        attempts as f64 / ok.max(1) as f64,
        1e6 * secs / n as f64
    );
    let (mut sols, mut worst) = (0, 0.0f64);
    let mut found = 0;
    for _ in 0..n {
        let q: [f64; 6] = std::array::from_fn(|_| rng.random_range(-3.1..3.1));
        let target = UR10.fk(&q);
        let all = UR10.ik(&target);
        sols += all.len();
        for s in &all {
            let (dp, dr) = err(&UR10.fk(s), &target);
            worst = worst.max(dp).max(dr);
        }
        let wrap = |a: f64| {
            (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
        };
        if all
            .iter()
            .any(|s| (0..6).all(|k| wrap(s[k] - q[k]).abs() < 1e-6))
        {
            found += 1;
        }
    }
    println!(
        "UR10 closed form: {:.2} solutions per target on average, worst FK error of any solution {worst:.2e} (m or rad), the sampled configuration recovered {found}/{n}",
        sols as f64 / n as f64
    );
}
