//! Viscoelastic flexures in a FROG grasp (thesis §4.1.4): held at a soft-mode tension,
//! the relaxing flexures hand torque to the contacts, so the grip grows while the linear
//! flexures' grip stays (the thesis predicts ≈ +120 % after 500 s at ε = 0.1 N from a
//! single-contact estimate, and measured no change in holding force).

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{CableCloseOptions, TensionLimit, cable_close};
use graspkit_simulation::viscoelastic::Viscoelastic;
use graspkit_spatial::{Pose, Rotation, Vec3};

/// The total normal force when the close ended and after a 60 s hold, N.
fn soft_grasp(viscoelastic: Option<Viscoelastic>) -> (f64, f64) {
    let g = builtin("frog").unwrap();
    let ball = SimObject::new(&shapes::sphere(0.035, 32, 16), Some(0.1), 1000.0, 200).unwrap();
    let X_OG = Pose::from_parts(
        Vec3::ZERO,
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    let mut options = CableCloseOptions {
        // A soft-mode cap: 0.9 N, about FROG's f_nc at this ball plus c + ε.
        limit: TensionLimit::Constant(0.9),
        duration: 30.0,
        hold: 60.0,
        viscoelastic,
        ..CableCloseOptions::default()
    };
    options.settings.link_density = 1020.0;
    let out = cable_close(&g, &ball, &X_OG, &options).unwrap();
    assert!(out.settled);
    let total = |c: &[(usize, f64)]| c.iter().map(|c| c.1).sum::<f64>();
    (total(&out.closed_contacts), total(&out.contacts))
}

#[test]
fn relaxing_flexures_tighten_a_held_soft_grasp_and_linear_ones_do_not() {
    let (linear_closed, linear_held) = soft_grasp(None);
    let (visco_closed, visco_held) = soft_grasp(Some(Viscoelastic::frog_reference()));
    assert!(linear_closed > 0.0 && visco_closed > 0.0);
    // Measured: +4.7 % (linear: the hand settling on the ball), +15.2 % (viscoelastic).
    let (linear, visco) = (linear_held / linear_closed, visco_held / visco_closed);
    assert!(
        (linear - 1.0).abs() < 0.08,
        "linear: {linear_closed:.3} N -> {linear_held:.3} N"
    );
    assert!(
        visco > 1.12 && visco - linear > 0.07,
        "viscoelastic: {visco_closed:.3} N -> {visco_held:.3} N (linear x{linear:.3})"
    );
}
