//! Belt pull-in: a fingertip grasp becomes an enveloping one and holds harder.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::*;
use graspkit_spatial::Pose;
use graspkit_spatial::{Mat3, Quat, Vec3};

/// The Velvet's mount frame E with its x along z of O and O's origin `height` above the
/// palm's base on the hand's axis.
fn held_at(height: f64) -> Pose {
    let r = Mat3::from_cols(Vec3::Z, Vec3::X, Vec3::Y);
    let X_OE = Pose::from_parts(Vec3::new(0.0, -height, 0.0), Quat::from_mat3(&r));
    X_OE * builtin("velvet").unwrap().X_EG()
}

fn check(mesh: graspkit_geometry::Mesh, height: f64, what: &str) {
    let g = builtin("velvet").unwrap();
    let o = SimObject::new(&mesh, Some(0.1), 1000.0, 200).unwrap();
    let q0 = vec![0.0; g.joints().len()];
    let r = pull_in(&g, &o, &held_at(height), &q0, &PullInOptions::default()).unwrap();
    let names = |c: &[(String, f64)]| c.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    let before = names(&r.contacts_before);
    let after = names(&r.contacts_after);
    // A fingertip grasp: only distal phalanges touch.
    assert!(
        before.iter().all(|n| n.ends_with("distal")),
        "{what}: before {before:?}"
    );
    // Pulled in: the proximal phalanges or the palm touch now.
    assert!(
        after.iter().any(|n| n.ends_with("proximal") || n == "palm"),
        "{what}: after {after:?}"
    );
    assert!(r.travel > 0.01, "{what}: moved {} m", r.travel);
    assert!(
        r.pull_out_after > 1.5 * r.pull_out_before,
        "{what}: pull-out {} N before, {} N after",
        r.pull_out_before,
        r.pull_out_after
    );
}

#[test]
fn a_cylinder_is_pulled_in_and_held_harder() {
    check(shapes::cylinder(0.02, 0.08, 48), 0.145, "cylinder");
}

#[test]
fn a_box_is_pulled_in_and_held_harder() {
    // 40 × 30 mm across the fingers, 80 mm along the joint axes.
    check(shapes::cuboid(Vec3::new(0.04, 0.03, 0.08)), 0.14, "box");
}

#[test]
fn a_gripper_without_belts_is_refused() {
    let g = builtin("robotiq-2f85").unwrap();
    let o = SimObject::new(&shapes::cuboid(Vec3::splat(0.04)), Some(0.1), 1000.0, 64).unwrap();
    let r = pull_in(
        &g,
        &o,
        &Pose::IDENTITY,
        &g.open_posture(),
        &PullInOptions::default(),
    );
    assert!(r.is_err());
}
