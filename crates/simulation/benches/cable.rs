//! FROG cable closes: `cargo bench -p graspkit-simulation --bench cable`.
//!
//! One hard-mode grasp (the spool winds in at 3.1 rad/s until the motor has held 10 N for
//! 0.3 s) on a 70 mm ball from above, the "close + hold"; against a contact-free
//! close of the same simulated length as the baseline (the contacts' share of the cost);
//! and one holding-force test (close, then pull the ball out at 1 mm/s until it leaves).

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{CableCloseOptions, cable_close};
use graspkit_simulation::holding::{HoldingEnd, HoldingOptions, holding_test};
use graspkit_spatial::{Pose, Rotation, Vec3};

fn main() {
    divan::main();
}

fn setup() -> (graspkit_gripper::Gripper, SimObject, Pose) {
    let g = builtin("frog").unwrap();
    let o = SimObject::new(&shapes::sphere(0.035, 32, 16), Some(0.1), 1000.0, 200).unwrap();
    let X_OG = Pose::from_parts(
        Vec3::ZERO,
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    (g, o, X_OG)
}

fn options() -> CableCloseOptions {
    let mut o = CableCloseOptions::default();
    o.settings.link_density = 1020.0;
    o
}

#[divan::bench(sample_count = 10)]
fn hard_grasp_of_a_70_mm_ball(b: divan::Bencher) {
    let (g, o, X_OG) = setup();
    let r = cable_close(&g, &o, &X_OG, &options()).unwrap();
    assert!(r.settled && r.contacts.len() == 5, "{:?}", r.contacts);
    b.bench_local(|| cable_close(&g, &o, &X_OG, &options()).unwrap());
}

#[divan::bench(sample_count = 10)]
fn contact_free_close_of_the_same_length(b: divan::Bencher) {
    let (g, o, X_OG) = setup();
    let length =
        cable_close(&g, &o, &X_OG, &options()).unwrap().steps as f64 * options().settings.dt;
    let free = CableCloseOptions {
        with_object: false,
        duration: length,
        ..options()
    };
    b.bench_local(|| cable_close(&g, &o, &X_OG, &free).unwrap());
}

#[divan::bench(sample_count = 3)]
fn holding_test_of_a_70_mm_ball_at_1_mm_per_s(b: divan::Bencher) {
    let (g, o, _) = setup();
    // The ball's top 5 mm under the palm, as `graspkit frog pull` places it.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.04 - g.X_EG().translation.z),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    let options = HoldingOptions {
        close: options(),
        ..HoldingOptions::default()
    };
    b.bench_local(|| {
        let out = holding_test(&g, &o, &X_OG, &options).unwrap();
        assert_eq!(out.end, HoldingEnd::Left);
        out
    });
}
