//! Friction-limit agreement and cost of engine settings:
//! `cargo run --release -p graspkit-simulation --example lift_settings`.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

fn main() {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(1.0), 1000.0, 64).unwrap();
    let X = Pose::from_parts(
        Vec3::ZERO,
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    println!(
        "| dt | substeps | PGS | F drop/hold threshold ÷ m(g+a)/(2μ), a = 3 | full protocol ms |"
    );
    println!("|---|---|---|---|---|");
    for (hz, sub, pgs) in [
        (480.0, 16, 4),
        (240.0, 16, 4),
        (240.0, 8, 4),
        (240.0, 8, 2),
        (480.0, 4, 1),
    ] {
        let settings = SimSettings {
            dt: 1.0 / hz,
            solver_iterations: sub,
            pgs_iterations: pgs,
            mu: 0.5,
            ..SimSettings::default()
        };
        let a = 3.0;
        let f_star = (9.80665 + a) / (2.0 * 0.5);
        let holds = |frac: f64| {
            let opts = LiftOptions {
                jaw_force: f_star * frac,
                lift: LiftProfile::ConstantAcceleration {
                    acceleration: a,
                    duration: 0.5,
                },
                shake: None,
                hold_time: 0.0,
                settings,
                ..LiftOptions::default()
            };
            lift_test(&g, &o, &X, &g.open_posture(), &opts).success
        };
        let (mut lo, mut hi) = (0.5, 2.0);
        for _ in 0..8 {
            let mid = 0.5 * (lo + hi);
            if holds(mid) { hi = mid } else { lo = mid }
        }
        let t = std::time::Instant::now();
        let opts = LiftOptions {
            settings: SimSettings {
                mu: 0.8,
                ..settings
            },
            ..LiftOptions::default()
        };
        let light = SimObject::new(&m, Some(0.2), 1000.0, 64).unwrap();
        let r = lift_test(&g, &light, &X, &g.open_posture(), &opts);
        println!(
            "| 1/{hz} | {sub} | {pgs} | {:.3} | {:.0} ({}) |",
            0.5 * (lo + hi),
            t.elapsed().as_secs_f64() * 1e3,
            if r.success {
                "held"
            } else {
                r.failure.map_or("?", |f| f.as_str())
            }
        );
    }
}
