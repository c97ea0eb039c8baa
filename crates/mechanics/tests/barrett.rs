//! The three-finger hand: revolute closing with coupled distal joints.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

#[test]
fn closing_on_a_sphere_from_above_is_force_closure() {
    let g = builtin::builtin("barrett").unwrap();
    let r = 0.035;
    let m = shapes::sphere(r, 64, 32);
    let object = MeshQuery::new(&m, &validate(&m));
    // G 13 cm from the mount; palm top 5 cm above G: G at the centre leaves 15 mm clearance.
    let X_OG = Pose::from_parts(Vec3::ZERO, Rotation::from_axis_angle(Vec3::X, PI));
    let q0 = g.posture(&[f64::NEG_INFINITY, 0.0]); // flexion 0, spread 0
    assert!(collision::colliding_links(&g, &X_OG, &q0, &object).is_empty());
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / r,
            mu: 0.5,
            edges: 8,
        },
    };
    let result = evaluate_grasp(&g, &object, &frame, &X_OG, &q0, true);
    let fingers: std::collections::HashSet<&str> = result
        .contacts
        .iter()
        .map(|c| &g.links()[c.link].name[..2])
        .collect();
    assert_eq!(
        fingers.len(),
        3,
        "every finger touches: {:?}",
        result.contacts
    );
    for c in &result.contacts {
        assert!((c.point.length() - r).abs() < 1e-3, "on the sphere: {c:?}");
        assert!(c.normal.dot(-c.point.normalize()) > 0.95, "{c:?}");
    }
    assert!(result.collision.is_empty(), "{:?}", result.collision);
    assert!(result.quality.force_closure);
    assert!(
        result.quality.epsilon > 0.1,
        "epsilon {}",
        result.quality.epsilon
    );
    // Distal joints follow their proximal joint (1/3) until the proximal link is blocked,
    // then break away and close on: never less than the coupling, and here every finger
    // wraps so that both of its phalanges touch.
    for f in ["f1", "f2", "f3"] {
        let flex = result.q[g.joint_index(&format!("{f}_flex")).unwrap()];
        let distal = result.q[g.joint_index(&format!("{f}_distal")).unwrap()];
        assert!(
            distal >= flex / 3.0 - 1e-12,
            "{f}: distal {distal} < flex/3 {}",
            flex / 3.0
        );
        assert!(flex > 0.0 && flex < 2.44, "{f} flexed {flex}");
        let links: std::collections::HashSet<&str> = result
            .contacts
            .iter()
            .map(|c| g.links()[c.link].name.as_str())
            .filter(|n| n.starts_with(f))
            .collect();
        assert_eq!(links.len(), 2, "{f} wraps: {links:?}");
    }
    eprintln!(
        "barrett on a 35 mm sphere: {} contacts, epsilon {:.4}",
        result.contacts.len(),
        result.quality.epsilon
    );
}

#[test]
fn spread_moves_both_side_fingers_symmetrically() {
    let g = builtin::builtin("barrett").unwrap();
    let q = g.posture(&[0.0, 0.6]);
    assert!((q[g.joint_index("f1_spread").unwrap()] - 0.6).abs() < 1e-15);
    assert!((q[g.joint_index("f2_spread").unwrap()] + 0.6).abs() < 1e-15);
    let X_EL = kinematics::link_poses(&g, &q);
    let tip = |name: &str| X_EL[g.link_index(name).unwrap()].translation;
    assert!(
        (tip("f1_distal").x + tip("f2_distal").x).abs() < 1e-12,
        "{:?} {:?} {q:?}",
        tip("f1_distal"),
        tip("f2_distal")
    );
}

#[test]
fn approach_then_close_from_twenty_centimetres_above() {
    let g = builtin::builtin("barrett").unwrap();
    let r = 0.035;
    let m = shapes::sphere(r, 64, 32);
    let object = MeshQuery::new(&m, &validate(&m));
    let start = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.2),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let q0 = g.posture(&[f64::NEG_INFINITY, 0.0]);
    let ap = approach::approach(&g, &start, &q0, &object, 0.5);
    assert_eq!(ap.touching, Some(g.link_index("palm").unwrap()));
    // G starts 0.2 m up; the palm top, 50 mm behind G, stops 0.5 mm above the sphere top.
    let expected = (0.2 + 0.05 - r) - approach::APPROACH_CLEARANCE;
    assert!(
        (ap.distance - expected).abs() < 1e-9,
        "{} vs {expected}",
        ap.distance
    );
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / r,
            mu: 0.5,
            edges: 8,
        },
    };
    let result = evaluate_grasp(&g, &object, &frame, &ap.X_OG, &q0, true);
    assert!(result.quality.force_closure, "{result:?}");
    // Nothing in reach: the full distance, no touch.
    let far = approach::approach(
        &g,
        &Pose::from_translation(Vec3::new(1.0, 0.0, 0.0)),
        &q0,
        &object,
        0.3,
    );
    assert_eq!((far.distance, far.touching), (0.3, None));
}

#[test]
fn a_thin_plate_in_the_fingertip_sweep_is_not_tunnelled() {
    // The coarse closing steps (64 over the joint range: up to ~5 mm at the thumb's tip)
    // could only skip an obstacle if a step moved a link further than its own thickness plus
    // the obstacle's. Guard: a 2.2 mm plate across the thumb's (f3) sweep, at 12 offsets.
    let g = builtin::builtin("barrett").unwrap();
    let q0 = g.posture(&[f64::NEG_INFINITY, 0.0]);
    let X_OG = Pose::IDENTITY;
    let mut tunnelled = 0;
    for k in 0..12 {
        let offset = 0.0002 * k as f64;
        let plate = shapes::cuboid(Vec3::new(0.03, 0.0022, 0.06));
        let plate = graspkit_geometry::Mesh::new(
            "plate",
            plate
                .vertices()
                .iter()
                .map(|v| *v + Vec3::new(0.0, -0.02 - offset, 0.05))
                .collect(),
            plate.triangles().to_vec(),
        )
        .unwrap();
        let object = MeshQuery::new(&plate, &validate(&plate));
        assert!(
            collision::colliding_links(&g, &X_OG, &q0, &object).is_empty(),
            "start clear at {offset}"
        );
        let c = close::close(&g, &X_OG, &q0, &object);
        assert!(
            collision::colliding_links(&g, &X_OG, &c.q, &object).is_empty(),
            "offset {offset}: {c:?}"
        );
        if !c
            .touching
            .iter()
            .any(|&l| g.links()[l].name.starts_with("f3"))
        {
            tunnelled += 1;
        }
    }
    assert_eq!(
        tunnelled, 0,
        "the thumb passed through the plate at {tunnelled} of 12 offsets"
    );
}
