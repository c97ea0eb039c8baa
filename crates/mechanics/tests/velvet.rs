//! Underactuated two-finger gripper: pinch at the fingertips vs envelope deep in the hand.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::collections::BTreeSet;
use std::f64::consts::PI;

/// Closes the velvet gripper on a 40 mm cube whose centre is `depth` metres from the palm
/// top along the approach axis; returns the names of the links in contact.
fn close_at_depth(depth: f64) -> (BTreeSet<String>, GraspEvaluation, Gripper) {
    let g = builtin::builtin("velvet").unwrap();
    let m = shapes::cuboid(Vec3::splat(0.04));
    let object = MeshQuery::new(&m, &validate(&m));
    // G is 60 mm past the palm top (0.1 m from E; palm top at 0.04). From above: the cube
    // centre sits `depth` beyond the palm top.
    let g_to_centre = depth - 0.06;
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, g_to_centre),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let q0 = g.posture(&[-1.0]); // fully open (proximal at -0.3 rad)
    assert!(
        collision::colliding_links(&g, &X_OG, &q0, &object).is_empty(),
        "pre-shape collides at depth {depth}"
    );
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.0346,
            mu: 0.5,
            edges: 8,
        },
    };
    let r = evaluate_grasp(&g, &object, &frame, &X_OG, &q0, true);
    let links = r
        .contacts
        .iter()
        .map(|c| g.links()[c.link].name.clone())
        .collect();
    (links, r, g)
}

#[test]
fn fingertip_pinch_and_deep_envelope_touch_different_links() {
    let (pinch, pr, _) = close_at_depth(0.09);
    let (envelope, er, g) = close_at_depth(0.025);
    assert!(
        pinch.iter().all(|l| l.ends_with("_distal")),
        "pinch: {pinch:?}"
    );
    assert!(
        pinch.contains("left_distal") && pinch.contains("right_distal"),
        "pinch: {pinch:?}"
    );
    // Regression: a distal phalanx touched the spot where the other finger's proximal
    // phalanx touched, and clustering across links dropped that proximal contact.
    assert!(
        envelope.contains("left_proximal") && envelope.contains("right_proximal"),
        "envelope: {envelope:?}"
    );
    // Deep in the hand the proximal phalanges hold the cube; the distal ones broke away,
    // curled on under it and stopped where they met (self-collision), without crossing.
    assert!(
        envelope.iter().all(|l| l.ends_with("_proximal")),
        "envelope: {envelope:?}"
    );
    assert!(er.self_collision.is_empty(), "{:?}", er.self_collision);
    assert!(er.quality.force_closure, "{:?}", er.quality);
    assert_ne!(pinch, envelope);
    assert!(pr.collision.is_empty() && er.collision.is_empty());
    // In the envelope the distal joints broke away from the 1/2 coupling.
    let prox = er.q[g.joint_index("left_proximal_joint").unwrap()];
    let dist = er.q[g.joint_index("left_distal_joint").unwrap()];
    assert!(dist > 0.5 * prox + 1e-6, "distal {dist} vs proximal {prox}");
    eprintln!(
        "velvet pinch: {pinch:?} eps {:.4}; envelope: {envelope:?} eps {:.4}",
        pr.quality.epsilon, er.quality.epsilon
    );
}

#[test]
fn closing_on_nothing_stops_where_the_fingers_meet() {
    let g = builtin::builtin("velvet").unwrap();
    let far = shapes::cuboid(Vec3::splat(0.01));
    let object = MeshQuery::new(&far, &validate(&far));
    let X_OG = Pose::from_translation(Vec3::new(1.0, 0.0, 0.0));
    let q0 = g.posture(&[-1.0]);
    let c = close::close(&g, &X_OG, &q0, &object);
    assert!(c.touching.is_empty());
    let prox = c.q[g.joint_index("left_proximal_joint").unwrap()];
    assert!(prox > 0.1, "the fingers closed: {:?}", c.q);
    // Regression: the fingers used to pass through each other.
    assert!(
        collision::self_collisions(&g, &c.q).is_empty(),
        "{:?}",
        collision::self_collisions(&g, &c.q)
    );
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 10.0,
            mu: 0.5,
            edges: 8,
        },
    };
    assert!(
        evaluate_grasp(&g, &object, &frame, &X_OG, &q0, true)
            .self_collision
            .is_empty()
    );
}
