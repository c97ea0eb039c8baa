//! Underactuated closing: the Velvet's distal phalanges wrap once the proximal ones stop.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::lift::{Run, closing_drives};
use graspkit_simulation::*;
use graspkit_spatial::Pose;
use graspkit_spatial::{Mat3, Quat, Vec3};

/// The Velvet's mount frame E with its x along the cylinder's axis (z of O) and the
/// cylinder's axis `height` above the palm's base, between the proximal phalanges.
fn around_cylinder(height: f64) -> Pose {
    // Columns: E's x, y, z in O.
    let r = Mat3::from_cols(Vec3::Z, Vec3::X, Vec3::Y);
    let X_OE = Pose::from_parts(Vec3::new(0.0, -height, 0.0), Quat::from_mat3(&r));
    let g = builtin("velvet").unwrap();
    X_OE * g.X_EG()
}

fn close(height: f64, radius: f64) -> (Vec<f64>, Vec<(usize, f64)>, graspkit_gripper::Gripper) {
    let g = builtin("velvet").unwrap();
    let m = shapes::cylinder(radius, 0.1, 48);
    let o = SimObject::new(&m, Some(0.2), 1000.0, 200).unwrap();
    let drives = closing_drives(&g, 40.0);
    let q0 = vec![0.0; g.joints().len()];
    let X_OG = around_cylinder(height);
    assert!(lift::start_penetration(&g, &o, &X_OG, &q0) < 1e-3);
    let w = GraspWorld::new(&g, &o, &X_OG, &q0, &drives, &SimSettings::default());
    let mut run = Run::new(w, &g, None);
    run.close(&g, 1.5, 0.5);
    (run.world.joint_values(&g), run.world.contacts(), g)
}

#[test]
fn blocked_proximal_phalanges_let_the_distal_ones_wrap() {
    // A 28 mm cylinder 70 mm above the palm's base (30 mm above its top): the proximal
    // phalanges stop on its sides, the distal ones fold over it.
    let (q, contacts, g) = close(0.07, 0.028);
    let j = |name: &str| g.joints().iter().position(|j| j.name == name).unwrap();
    let (lp, ld) = (q[j("left_proximal_joint")], q[j("left_distal_joint")]);
    let (rp, rd) = (q[j("right_proximal_joint")], q[j("right_distal_joint")]);
    // The kinematic coupling would give distal = 0.5 proximal; the transmission drove them
    // further once the proximal ones were blocked.
    assert!(ld > 0.5 * lp + 0.2 && rd > 0.5 * rp + 0.2, "{q:?}");
    let names: Vec<&str> = contacts
        .iter()
        .map(|&(l, _)| g.links()[l].name.as_str())
        .collect();
    for want in [
        "left_proximal",
        "left_distal",
        "right_proximal",
        "right_distal",
    ] {
        assert!(names.contains(&want), "{want} not in {names:?}");
    }
}
