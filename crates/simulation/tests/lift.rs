//! The lift test against analytic limits and its failure verdicts.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

/// From above, G's +z (approach) down −z of O, closing along y of O, G `z` above O's origin.
fn from_above(z: f64) -> Pose {
    Pose::from_parts(
        Vec3::new(0.0, 0.0, z),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    )
}

fn holds(force: f64, acceleration: f64) -> bool {
    let g = builtin("robotiq-2f85").unwrap();
    // 40 × 50 × 40 mm, 1 kg, grasped through its centre of mass across the 50 mm sides.
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(1.0), 1000.0, 64).unwrap();
    let options = LiftOptions {
        jaw_force: force,
        lift: LiftProfile::ConstantAcceleration {
            acceleration,
            duration: 0.5,
        },
        shake: None,
        hold_time: 0.0,
        settings: SimSettings {
            mu: 0.5,
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    };
    let r = lift_test(&g, &o, &from_above(0.0), &g.open_posture(), &options);
    assert!(
        !matches!(
            r.failure,
            Some(Failure::PenetratesAtStart { .. } | Failure::ClosedOnNothing)
        ),
        "{r:?}"
    );
    // The squeeze is the commanded force on each jaw.
    for (_, f) in &r.contacts_closed {
        assert!((f - force).abs() < 0.01 * force, "{f} vs {force}");
    }
    r.success
}

#[test]
fn the_jaws_hold_above_the_friction_limit_and_drop_below_it() {
    // Two jaws, μ 0.5, 1 kg lifted with acceleration a: friction 2 μ F must carry
    // m (g + a), so F* = m (g + a) / (2 μ).
    for a in [0.0, 3.0] {
        let f_star = 1.0 * (9.80665 + a) / (2.0 * 0.5);
        assert!(!holds(0.9 * f_star, a), "a {a}: held at 0.9 F*");
        assert!(holds(1.1 * f_star, a), "a {a}: dropped at 1.1 F*");
    }
}

#[test]
fn an_open_hand_inside_the_object_penetrates_at_start() {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.12));
    let o = SimObject::new(&m, Some(0.5), 1000.0, 64).unwrap();
    let r = lift_test(
        &g,
        &o,
        &from_above(0.0),
        &g.open_posture(),
        &LiftOptions::default(),
    );
    match r.failure {
        Some(Failure::PenetratesAtStart { depth }) => assert!(depth > 0.005, "{depth}"),
        other => panic!("{other:?}"),
    }
    assert!(!r.success);
}

#[test]
fn jaws_beside_the_object_close_on_nothing() {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(0.5), 1000.0, 64).unwrap();
    let beside = Pose::from_translation(Vec3::new(0.2, 0.0, 0.0)) * from_above(0.0);
    let r = lift_test(&g, &o, &beside, &g.open_posture(), &LiftOptions::default());
    assert_eq!(r.failure, Some(Failure::ClosedOnNothing));
    assert!(r.contacts_closed.is_empty());
}

/// The robotiq-2f85, a 40 × 50 × 40 mm box of 0.3 kg and the default protocol recorded
/// every 24 steps.
fn light_box_recorded() -> (
    graspkit_gripper::Gripper,
    graspkit_geometry::Mesh,
    SimObject,
    LiftOptions,
) {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(0.3), 1000.0, 64).unwrap();
    let options = LiftOptions {
        record_every: Some(24),
        ..LiftOptions::default()
    };
    (g, m, o, options)
}

#[test]
fn a_light_box_survives_the_full_protocol_and_the_run_repeats_exactly() {
    let (g, _, o, options) = light_box_recorded();
    let r = lift_test(&g, &o, &from_above(0.0), &g.open_posture(), &options);
    assert!(r.success, "{r:?}");
    assert!(r.slip < 0.02);
    let names: Vec<&str> = r.contacts_end.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["left_finger", "right_finger"]);
    // Close, settle 0.25, lift 1, shake 2, hold 0.5.
    assert!(r.simulated > 3.75 && r.simulated < 5.0, "{}", r.simulated);
    let tr = r.trajectory.as_ref().unwrap();
    assert_eq!(tr.links.len(), g.links().len());
    assert!(tr.frames.len() > 40);
    // At the end the object is about 10 cm higher than it started.
    let last = tr.frames.last().unwrap();
    assert!(
        (last.object.position.z - 0.1).abs() < 0.02,
        "{:?}",
        last.object
    );
    let again = lift_test(&g, &o, &from_above(0.0), &g.open_posture(), &options);
    assert_eq!(again.trajectory, r.trajectory);
    assert_eq!(again.slip, r.slip);
}

#[test]
fn a_recorded_run_plays_back_as_an_animated_gltf() {
    let (g, m, o, options) = light_box_recorded();
    let r = lift_test(&g, &o, &from_above(0.0), &g.open_posture(), &options);
    let tr = r.trajectory.unwrap();
    let glb = tr.to_glb(&g, &m);
    let doc = gltf::Gltf::from_slice(&glb).unwrap();
    let anims: Vec<_> = doc.animations().collect();
    assert_eq!(anims.len(), 1);
    // Translation and rotation for the object and every link with geometry.
    let channels: Vec<_> = anims[0].channels().collect();
    assert_eq!(channels.len(), 2 * (1 + g.links().len()));
    let input = channels[0].sampler().input();
    assert_eq!(input.count(), tr.frames.len());
    // The object's node starts where the recording does.
    let node = channels[0].target().node();
    assert_eq!(node.name(), Some("object"));
    let (t, _, _) = node.transform().decomposed();
    let p0 = &tr.frames[0].object.position;
    assert!((t[2] as f64 - p0.z).abs() < 1e-6);
}

#[test]
fn pads_on_the_sixteen_gon_ends_of_a_prism_hold_it() {
    // Regression (issue 14): parry clips a contact against only four vertices of a
    // polyhedron's face, so pads on a low-poly loaf's 16-gon ends touched at one point,
    // sank through it and let it slip or drop (27 of 58 planned grasps; MuJoCo held 57).
    let g = builtin("robotiq-2f85").unwrap();
    // Axis along y: the jaws close on its ends.
    let turn = Pose::from_parts(
        Vec3::ZERO,
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::FRAC_PI_2),
    );
    let m = shapes::cylinder(0.03, 0.05, 16).transformed(&turn);
    let o = SimObject::new(&m, Some(0.3), 1000.0, 64).unwrap();
    for x in [0.0, 0.012] {
        let X_OG = Pose::from_parts(Vec3::new(x, 0.0, 0.0), from_above(0.0).rotation);
        let r = lift_test(&g, &o, &X_OG, &g.open_posture(), &LiftOptions::default());
        assert!(r.success && r.slip < 0.005, "x {x}: {r:?}");
    }
}
