//! A pick from a surface (`ClosingMode::OnSupport`): the object stands on a table under
//! gravity while the jaws close; the table's friction resists the first jaw's push, and a
//! hand that would start inside the table cannot grasp.

use graspkit_geometry::shapes;
use graspkit_gripper::ClosingMode;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::start::{resting_height, support_penetration};
use graspkit_simulation::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

/// From above, G's +z (approach) down −z of O, closing along y of O, G at `p` in O.
fn from_above(p: Vec3) -> Pose {
    Pose::from_parts(p, Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI))
}

/// A 40 × 50 × 80 mm box of `mass` kg (its lowest face at z = −0.04 of O).
fn tall_box(mass: f64) -> SimObject {
    SimObject::new(
        &shapes::cuboid(Vec3::new(0.04, 0.05, 0.08)),
        Some(mass),
        1000.0,
        64,
    )
    .unwrap()
}

fn options(mode: ClosingMode, jaw_force: f64, mu: f64) -> LiftOptions {
    LiftOptions {
        jaw_force,
        closing_mode: Some(mode),
        settings: SimSettings {
            mu,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    }
}

#[test]
fn a_box_on_the_table_is_closed_on_where_it_stands_and_lifted_off() {
    let g = builtin("robotiq-2f85").unwrap();
    let o = tall_box(0.2);
    let grasp = from_above(Vec3::new(0.0, 0.0, 0.02));
    let on = lift_test(
        &g,
        &o,
        &grasp,
        &g.open_posture(),
        &options(ClosingMode::OnSupport, 40.0, 0.5),
    );
    assert!(on.success, "{on:?}");
    // Centred jaws: the box neither sinks into the table nor is pushed along it.
    assert!(on.closing_shift < 2e-3, "{}", on.closing_shift);
    let free = lift_test(
        &g,
        &o,
        &grasp,
        &g.open_posture(),
        &options(ClosingMode::Free, 40.0, 0.5),
    );
    assert!(free.success, "{free:?}");
    // The table shows in neither verdict's contacts: only the hand's links are listed.
    assert!(
        on.contacts_closed
            .iter()
            .all(|(l, _)| l.contains("pad") || l.contains("finger")),
        "{:?}",
        on.contacts_closed
    );
}

#[test]
fn a_hand_reaching_below_the_table_top_cannot_start() {
    let g = builtin("robotiq-2f85").unwrap();
    // A flat 30 mm box, G 12 mm below its centre: the fingertips reach under its foot,
    // into the table, while the palm stays above its top.
    let o = SimObject::new(
        &shapes::cuboid(Vec3::new(0.04, 0.05, 0.03)),
        Some(0.2),
        1000.0,
        64,
    )
    .unwrap();
    let low = from_above(Vec3::new(0.0, 0.0, -0.012));
    let q = g.open_posture();
    let depth = support_penetration(&g, &low, &q, resting_height(&o));
    assert!(depth > 1e-3, "{depth}");
    let r = lift_test(
        &g,
        &o,
        &low,
        &q,
        &options(ClosingMode::OnSupport, 40.0, 0.5),
    );
    assert!(
        matches!(r.failure, Some(Failure::HandInSupport { .. })),
        "{r:?}"
    );
    let free = lift_test(&g, &o, &low, &q, &options(ClosingMode::Free, 40.0, 0.5));
    assert!(
        !matches!(free.failure, Some(Failure::HandInSupport { .. })),
        "{free:?}"
    );
    // The gripper's own metadata chooses when the options do not.
    let picking = g.with_closing_mode(ClosingMode::OnSupport);
    let by_metadata = LiftOptions {
        closing_mode: None,
        ..options(ClosingMode::Free, 40.0, 0.5)
    };
    let r = lift_test(&picking, &o, &low, &q, &by_metadata);
    assert!(
        matches!(r.failure, Some(Failure::HandInSupport { .. })),
        "{r:?}"
    );
}

/// The closing shift of `mass` kg under jaws of `force` N grasping 15 mm off the box's
/// centre along the closing axis.
fn off_centre_shift(mode: ClosingMode, mass: f64, force: f64) -> f64 {
    let g = builtin("robotiq-2f85").unwrap();
    let o = tall_box(mass);
    let grasp = from_above(Vec3::new(0.0, 0.015, 0.02));
    lift_test(
        &g,
        &o,
        &grasp,
        &g.open_posture(),
        &options(mode, force, 0.5),
    )
    .closing_shift
}

#[test]
fn the_table_holds_back_the_first_jaws_push_that_moves_a_floating_box() {
    // 1 kg at μ 0.5: the table resists up to μ m g = 4.9 N. The first jaw to touch pushes
    // with its closing motor, which reaches only a fraction of its force limit before the
    // squeeze (`GraspWorld::squeeze`): a floating box is pushed across to the other jaw, a
    // box on the table stays where it stands, whatever the jaw force.
    for force in [2.0, 40.0] {
        let floating = off_centre_shift(ClosingMode::Free, 1.0, force);
        assert!(floating > 0.012, "{force} N: {floating}");
        let standing = off_centre_shift(ClosingMode::OnSupport, 1.0, force);
        assert!(standing < 1e-3, "{force} N: {standing}");
    }
}
