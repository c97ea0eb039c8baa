//! Modular grippers from descriptions.

use graspkit_design::modular::*;
use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::kinematics;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

fn desc(base: BaseType, fingers: &[usize]) -> ModularDescription {
    ModularDescription {
        base,
        fingers: fingers.to_vec(),
        module: ModuleSpec::Y1,
        orientations: vec![],
    }
}

#[test]
fn every_base_type_builds_with_one_joint_per_module() {
    for base in BaseType::ALL {
        for fingers in [vec![1], vec![2, 3], vec![1, 1, 1, 1]] {
            let g = modular(&desc(base, &fingers)).unwrap();
            let modules: usize = fingers.iter().sum();
            assert_eq!(g.joints().len(), modules);
            assert_eq!(g.links().len(), modules + 1);
            assert_eq!(g.actuated_joints().count(), modules);
            assert_eq!(g.eigengrasps().basis.len(), 2);
            // Straight fingers: each tip is (modules × 80 mm) above the base plate.
            let X_EL = kinematics::link_poses(&g, &vec![0.0; modules]);
            for (f, &n) in fingers.iter().enumerate() {
                let tip = g.link_index(&format!("f{f}_m{}", n - 1)).unwrap();
                assert!((X_EL[tip].translation.z - (n - 1) as f64 * 0.08).abs() < 1e-12);
            }
        }
    }
    assert!(modular(&desc(BaseType::Linear, &[])).is_err());
    assert!(modular(&desc(BaseType::Linear, &[2, 0])).is_err());
}

#[test]
fn circular_fingers_bend_toward_the_centre() {
    let g = modular(&desc(BaseType::Circular, &[1, 1, 1])).unwrap();
    let straight = kinematics::link_poses(&g, &[0.0; 3]);
    let bent = kinematics::link_poses(&g, &[0.5; 3]);
    for l in 1..4 {
        let tip = |poses: &[Pose]| poses[l] * Vec3::new(0.0, 0.0, 0.08);
        let r0 = tip(&straight).truncate().length();
        let r1 = tip(&bent).truncate().length();
        assert!(r1 < r0, "finger {l}: {r1} !< {r0}");
    }
}

#[test]
fn a_thumb_faces_the_other_fingers() {
    // [2, 1, 1]: the two-module finger alone at -y, bending toward +y; the others in a row
    // at +y bending toward -y (two facing rows would set the last finger alone instead).
    let g = modular(&desc(BaseType::Thumb, &[2, 1, 1])).unwrap();
    let straight = kinematics::link_poses(&g, &[0.0; 4]);
    let bent = kinematics::link_poses(&g, &[0.5; 4]);
    let base_y = |f: usize| {
        let l = g.link_index(&format!("f{f}_m0")).unwrap();
        straight[l].translation.y
    };
    assert!(base_y(0) < 0.0 && base_y(1) > 0.0 && base_y(2) > 0.0);
    assert!(
        base_y(0).abs() > 0.05,
        "the rows are a module and a half apart"
    );
    for f in 0..3 {
        let l = g.link_index(&format!("f{f}_m0")).unwrap();
        let tip = |poses: &[Pose]| (poses[l] * Vec3::new(0.0, 0.0, 0.08)).y;
        // Each tip moves toward the other side.
        assert!(tip(&bent).abs() < tip(&straight).abs(), "finger {f}");
        assert_eq!(tip(&bent).signum(), base_y(f).signum());
    }
    let rows = modular(&desc(BaseType::Opposable, &[2, 1, 1])).unwrap();
    let l = rows.link_index("f2_m0").unwrap();
    assert!(kinematics::link_poses(&rows, &[0.0; 4])[l].translation.y < 0.0);
}

#[test]
fn opposable_two_by_two_grasps_a_box() {
    let g = modular(&ModularDescription::default_pair()).unwrap();
    // 40 mm deep: narrower than the 50 mm modules, so its corners press inside their faces.
    let m = shapes::cuboid(Vec3::new(0.04, 0.06, 0.05));
    let object = MeshQuery::new(&m, &validate(&m));
    // G is one module (80 mm) above the plate; from above, with the 50 mm tall box centred
    // 35 mm behind G, i.e. between the first modules: they stop on its sides and the tip
    // modules curl over its top.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, -0.035),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let q0 = vec![0.0; g.joints().len()];
    assert!(collision::colliding_links(&g, &X_OG, &q0, &object).is_empty());
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.043,
            mu: 0.5,
            edges: 8,
        },
    };
    let r = evaluate_grasp(&g, &object, &frame, &X_OG, &q0, true);
    assert!(r.collision.is_empty(), "{:?}", r.collision);
    assert!(r.quality.force_closure, "{:?} {:?}", r.quality, r.contacts);
    let links: std::collections::BTreeSet<&str> = r
        .contacts
        .iter()
        .map(|c| g.links()[c.link].name.as_str())
        .collect();
    // Both base modules stop on the box sides; the tips curl under it until they touch the
    // box or meet each other (self-collision stops them: no crossing).
    assert!(
        links.contains("f0_m0") && links.contains("f1_m0"),
        "{links:?}"
    );
    assert!(links.len() >= 3, "{links:?}");
    assert!(r.self_collision.is_empty(), "{:?}", r.self_collision);
}

#[test]
fn each_module_takes_its_own_orientation() {
    // The old global twist (every second module turned) is the assembly [90°, 0°].
    let twisted = ModularDescription {
        orientations: vec![vec![PI / 2.0, 0.0]],
        ..desc(BaseType::Linear, &[3])
    };
    let g = modular(&twisted).unwrap();
    assert!(g.name().ends_with("-f0-t90.0"), "{}", g.name());
    // Bending only the middle module moves the tip sideways (along x of the base), not
    // toward -y as a parallel assembly does.
    let straight = kinematics::link_poses(&g, &[0.0; 3]);
    let bent = kinematics::link_poses(&g, &[0.0, 0.5, 0.0]);
    let tip = |poses: &[Pose]| poses[3] * Vec3::new(0.0, 0.0, 0.08);
    let d = tip(&bent) - tip(&straight);
    assert!(d.x.abs() > 0.05 && d.y.abs() < 1e-12, "{d:?}");
    let parallel = modular(&desc(BaseType::Linear, &[3])).unwrap();
    let d = tip(&kinematics::link_poses(&parallel, &[0.0, 0.5, 0.0]))
        - tip(&kinematics::link_poses(&parallel, &[0.0; 3]));
    assert!(d.y < -0.05 && d.x.abs() < 1e-12, "{d:?}");
    let axis = |poses: &[Pose], l: usize| poses[l].rotation * Vec3::X;
    // The first and third modules stay parallel to each other.
    assert!((axis(&straight, 1) - axis(&straight, 3)).length() < 1e-12);
    assert!(axis(&straight, 1).dot(axis(&straight, 2)).abs() < 1e-12);
    // Only the last module turned: the first two bend in one plane, the third across it.
    let last = modular(&ModularDescription {
        orientations: vec![vec![0.0, PI / 2.0]],
        ..desc(BaseType::Linear, &[3])
    })
    .unwrap();
    let p = kinematics::link_poses(&last, &[0.0; 3]);
    assert!((axis(&p, 1) - axis(&p, 2)).length() < 1e-12);
    assert!(axis(&p, 2).dot(axis(&p, 3)).abs() < 1e-12);
    // Per finger: turning the second finger's module leaves the first finger as it was.
    let two = modular(&ModularDescription {
        orientations: vec![vec![0.0], vec![PI / 2.0]],
        ..desc(BaseType::Circular, &[2, 2])
    })
    .unwrap();
    let plain = modular(&desc(BaseType::Circular, &[2, 2])).unwrap();
    let (pt, pp) = (
        kinematics::link_poses(&two, &[0.0; 4]),
        kinematics::link_poses(&plain, &[0.0; 4]),
    );
    assert!((axis(&pt, 2) - axis(&pp, 2)).length() < 1e-12);
    assert!(axis(&pt, 4).dot(axis(&pp, 4)).abs() < 1e-12);
    for bad in [
        vec![vec![f64::NAN]],
        vec![vec![0.0, 0.0]],       // a two-module finger has one module to turn
        vec![vec![0.0], vec![0.0]], // one finger only
    ] {
        let d = ModularDescription {
            orientations: bad.clone(),
            ..desc(BaseType::Linear, &[2])
        };
        assert!(modular(&d).is_err(), "{bad:?}");
    }
}
