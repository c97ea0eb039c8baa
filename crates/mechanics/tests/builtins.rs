//! Every built-in gripper: loads, is self-consistent, and grasps something.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

#[test]
fn every_builtin_is_consistent() {
    for name in builtin::NAMES {
        let g = builtin::builtin(name).unwrap_or_else(|| panic!("{name}"));
        let q = g.posture(&vec![0.0; g.eigengrasps().basis.len()]);
        for (v, j) in q.iter().zip(g.joints()) {
            assert!(
                *v >= j.lower - 1e-12 && *v <= j.upper + 1e-12,
                "{name}: {} = {v}",
                j.name
            );
        }
        assert!(
            kinematics::link_poses(&g, &q).iter().all(|p| p.is_finite()),
            "{name}"
        );
        assert!(
            g.actuated_joints()
                .any(|j| g.joints()[j].closing_velocity != 0.0),
            "{name} closes"
        );
        assert!(!g.contact_sets().is_empty(), "{name} has virtual contacts");
        let x = g.X_EG().rotation * Vec3::Z;
        assert!((x.length() - 1.0).abs() < 1e-12);
    }
    assert!(builtin::builtin("nope").is_none());
}

#[test]
fn belts_are_on_the_velvet_and_bop_fingers() {
    let velvet = builtin::builtin("velvet").unwrap();
    assert_eq!(velvet.active_surfaces().len(), 4);
    let bop = builtin::builtin("bop").unwrap();
    assert_eq!(bop.active_surfaces().len(), 4);
    for a in bop.active_surfaces() {
        assert!(bop.links()[a.link].name.ends_with("finger"));
        assert!(a.n_L.dot(a.drive_L).abs() < 1e-12);
    }
    // Bad belts are refused.
    let bad = ActiveSurface {
        name: "b".into(),
        link: 99,
        p_L: Vec3::ZERO,
        n_L: Vec3::Z,
        drive_L: Vec3::X,
        length: 0.1,
        width: 0.02,
    };
    assert!(
        builtin::builtin("bop")
            .unwrap()
            .with_active_surfaces(vec![bad.clone()])
            .is_err()
    );
    let skew = ActiveSurface {
        link: 1,
        drive_L: Vec3::Z,
        ..bad
    };
    assert!(
        builtin::builtin("bop")
            .unwrap()
            .with_active_surfaces(vec![skew])
            .is_err()
    );
}

#[test]
fn bop_fingertips_meet_the_object_first() {
    let g = builtin::builtin("bop").unwrap();
    let m = shapes::cuboid(Vec3::new(0.03, 0.04, 0.12));
    let object = MeshQuery::new(&m, &validate(&m));
    // From above, G 20 mm below the box top: the tilted fingers touch it with their tips.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.04),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let q0 = g.posture(&[f64::INFINITY]);
    let c = close::close(&g, &X_OG, &q0, &object);
    assert_eq!(c.touching.len(), 2, "{c:?}");
    // The first contacts are at the lower end of the fingers (away from the housing).
    let tip_z = 0.04 - 0.043; // G.z minus half the finger length
    for t in &c.touches {
        assert!(
            t.point.z < 0.04 && (t.point.z - tip_z).abs() < 0.01,
            "{t:?}"
        );
    }
}

#[test]
fn frog_wraps_a_sphere_with_all_five_fingers() {
    let g = builtin::builtin("frog").unwrap();
    let r = 0.03;
    let m = shapes::sphere(r, 48, 24);
    let object = MeshQuery::new(&m, &validate(&m));
    // Palm 70 mm above the sphere centre, fingers pointing down: the fingertips close
    // around its equator. (With the palm 40 mm up the tips curl under the sphere and nothing
    // holds it from above: rank 6 but no force closure, as it should be.)
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.07 - 0.05),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let q0 = g.posture(&[0.0]);
    assert!(collision::colliding_links(&g, &X_OG, &q0, &object).is_empty());
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / r,
            mu: 0.5,
            edges: 8,
        },
    };
    let res = evaluate_grasp(&g, &object, &frame, &X_OG, &q0, true);
    let fingers: std::collections::BTreeSet<&str> = res
        .contacts
        .iter()
        .map(|c| &g.links()[c.link].name[..2])
        .collect();
    assert_eq!(fingers.len(), 5, "{:?}", res.contacts);
    assert!(res.quality.force_closure, "{:?}", res.quality);
    assert!(res.quality.epsilon > 0.1, "{:?}", res.quality);
    assert!(res.self_collision.is_empty() && res.collision.is_empty());
}

#[test]
fn jaw_openings_match_the_published_strokes() {
    for (name, stroke) in [("robotiq-2f85", 0.085), ("panda-hand", 0.08), ("bop", 0.12)] {
        let g = builtin::builtin(name).unwrap();
        let open = g.max_jaw_opening().unwrap();
        assert!((open - stroke).abs() < 1e-9, "{name}: {open}");
        let q = g.posture(&[f64::NEG_INFINITY]);
        assert!(
            g.jaw_opening(&q).unwrap().abs() < 1e-9,
            "{name} closes fully"
        );
    }
    for name in ["barrett", "velvet", "frog"] {
        let g = builtin::builtin(name).unwrap();
        assert_eq!(g.max_jaw_opening(), None, "{name} is not a parallel jaw");
    }
}
