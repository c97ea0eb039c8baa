//! The Franka hand (loaded from its URDF and meshes) closing on a box.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

#[test]
fn panda_hand_closes_on_a_box_with_both_fingers() {
    let g = builtin::builtin("panda-hand").unwrap();
    let object = {
        let m = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
        MeshQuery::new(&m, &validate(&m))
    };
    // From above; the hand body reaches 0.066 m past the flange, G is 0.1034 m out: G 20 mm
    // below the box top leaves the hand clear.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.04),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.078,
            mu: 0.5,
            edges: 8,
        },
    };
    let r = evaluate_grasp(
        &g,
        &object,
        &frame,
        &X_OG,
        &g.posture(&[f64::INFINITY]),
        true,
    );
    assert!(r.collision.is_empty(), "{:?}", r.collision);
    assert!(r.contacts.len() >= 2, "{:?}", r.contacts);
    for c in &r.contacts {
        assert!((c.point.y.abs() - 0.025).abs() < 1e-6, "{c:?}");
    }
    let sides: std::collections::HashSet<usize> = r.contacts.iter().map(|c| c.link).collect();
    assert_eq!(sides.len(), 2, "both fingers touch");
    assert!(r.quality.force_closure);
}

#[test]
fn panda_virtual_contacts_lie_on_both_pads() {
    // Closing on a box face-on, every pad point of both fingers is on the face.
    let g = builtin::builtin("panda-hand").unwrap();
    let m = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
    let object = MeshQuery::new(&m, &validate(&m));
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.04),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let c = close::close(&g, &X_OG, &g.posture(&[f64::INFINITY]), &object);
    let options = ContactOptions {
        cluster_radius: 1e-3,
        ..ContactOptions::default()
    };
    let contacts = contacts::extract_contacts(&g, &X_OG, &c.q, &c.touching, &[], &object, &options);
    for finger in ["panda_leftfinger", "panda_rightfinger"] {
        let l = g.link_index(finger).unwrap();
        assert!(
            contacts.iter().filter(|c| c.link == l).count() >= 4,
            "{finger}: {contacts:?}"
        );
    }
}
