//! Forward kinematics, Jacobians, numerical IK on the Panda and closed-form IK on the UR arms.

use graspkit_robot::ur::{UR5, UR10};
use graspkit_robot::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use proptest::prelude::*;
use rand::{Rng, SeedableRng};

fn pose_error(a: &Pose, b: &Pose) -> (f64, f64) {
    pose_distance(a, b)
}

#[test]
fn the_panda_chain_has_seven_joints_and_its_zero_pose() {
    let p = panda();
    assert_eq!(p.dof(), 7);
    assert_eq!(p.joints[3].upper, 0.0);
    // At zero the flange is straight up: x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107.
    let X = p.fk(&[0.0; 7]);
    assert!(
        (X.translation - Vec3::new(0.088, 0.0, 0.926)).length() < 1e-9,
        "{}",
        X.translation
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]
    #[test]
    fn the_jacobian_matches_finite_differences(q in prop::array::uniform7(-1.5..1.5f64)) {
        let p = panda();
        let (X, J) = p.fk_and_jacobian(&q);
        let h = 1e-6;
        for c in 0..7 {
            let mut qh = q;
            qh[c] += h;
            let Xh = p.fk(&qh);
            let v = (Xh.translation - X.translation) / h;
            let mut dq = Xh.rotation * X.rotation.inverse();
            if dq.w < 0.0 { dq = -dq; }
            let (axis, angle) = dq.to_axis_angle();
            let w = axis * angle / h;
            for k in 0..3 {
                prop_assert!((J[(k, c)] - v[k]).abs() < 1e-5);
                prop_assert!((J[(3 + k, c)] - w[k]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn ur_chains_match_the_dh_product(q in prop::array::uniform6(-3.0..3.0f64)) {
        for arm in [UR5, UR10] {
            let (dp, dr) = pose_error(&arm.chain().fk(&q), &arm.fk(&q));
            prop_assert!(dp < 1e-12 && dr < 1e-12);
        }
    }

    #[test]
    fn every_closed_form_ur_solution_reaches_the_target(q in prop::array::uniform6(-3.0..3.0f64)) {
        for arm in [UR5, UR10] {
            let target = arm.fk(&q);
            let sols = arm.ik(&target);
            prop_assert!(!sols.is_empty());
            for s in &sols {
                let (dp, dr) = pose_error(&arm.fk(s), &target);
                prop_assert!(dp < 1e-9 && dr < 1e-9, "{} {s:?}: {dp} m, {dr} rad", arm.name);
            }
            // The configuration we started from is among them (angles wrapped).
            let wrap = |a: f64| (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
            let found = sols.iter().any(|s| (0..6).all(|k| (wrap(s[k] - q[k])).abs() < 1e-6));
            prop_assert!(found, "{}: {q:?} not among {sols:?}", arm.name);
        }
    }
}

#[test]
fn a_generic_ur10_pose_has_eight_distinct_solutions() {
    let q = [0.3, -1.1, 1.4, -0.9, 1.2, 0.5];
    let sols = UR10.ik(&UR10.fk(&q));
    assert_eq!(sols.len(), 8);
    for (i, a) in sols.iter().enumerate() {
        for b in &sols[i + 1..] {
            assert!((0..6).any(|k| (a[k] - b[k]).abs() > 1e-6), "{a:?} twice");
        }
    }
    // Out of reach: none.
    assert!(
        UR10.ik(&Pose::from_translation(Vec3::new(3.0, 0.0, 0.0)))
            .is_empty()
    );
}

#[test]
fn panda_ik_reaches_fk_targets_within_limits() {
    let p = panda();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let options = IkOptions::default();
    let (mut ok, n) = (0, 300);
    for i in 0..n {
        let q: Vec<f64> = p
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        let target = p.fk(&q);
        let opts = IkOptions { seed: i, ..options };
        if let Some(s) = solve(&p, &target, None, &opts) {
            let (dp, dr) = pose_error(&p.fk(&s.q), &target);
            assert!(dp < 1e-6 && dr < 1e-5, "{dp} m, {dr} rad");
            assert!(p.within_limits(&s.q, 0.0));
            ok += 1;
        }
    }
    assert!(ok as f64 >= 0.99 * n as f64, "{ok}/{n} solved");
}

#[test]
fn ik_respects_a_margin_and_fails_out_of_reach() {
    let p = panda();
    let q = [0.2, 0.3, -0.1, -1.5, 0.1, 1.8, 0.4];
    let target = p.fk(&q);
    let s = solve(
        &p,
        &target,
        None,
        &IkOptions {
            margin: 0.05,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(p.within_limits(&s.q, 0.05));
    let far = Pose::from_translation(Vec3::new(2.0, 0.0, 0.5));
    assert!(
        solve(
            &p,
            &far,
            None,
            &IkOptions {
                attempts: 5,
                ..Default::default()
            }
        )
        .is_none()
    );
}

#[test]
fn bad_urdf_chains_are_named() {
    let e = SerialChain::from_urdf("x.urdf", PANDA_URDF, "panda_link0", "nowhere").unwrap_err();
    assert!(
        e.to_string().starts_with("x.urdf: no link 'nowhere'"),
        "{e}"
    );
    let e = SerialChain::from_urdf("x.urdf", PANDA_URDF, "panda_hand", "panda_link0").unwrap_err();
    assert!(e.to_string().contains("is not below"), "{e}");
    let e = SerialChain::from_urdf("x.urdf", "<robot", "a", "b").unwrap_err();
    assert!(e.to_string().starts_with("x.urdf: "), "{e}");
}

#[test]
fn rotation_vectors_stay_accurate_for_tiny_angles() {
    for angle in [1e-12, 1e-9, 1e-6, 0.5, 3.0] {
        let q = graspkit_spatial::Rotation::from_axis_angle(Vec3::new(0.0, 0.6, 0.8), angle);
        let v = rotation_vector(q);
        assert!(
            (v.length() - angle).abs() < 1e-15 + 1e-12 * angle,
            "{angle}: {}",
            v.length()
        );
        assert!((v.normalize() - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-9);
    }
}

#[test]
fn chains_carry_their_links_frames_collision_shapes_and_speeds() {
    let p = panda();
    let names: Vec<&str> = p.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names[0], "panda_link0");
    assert_eq!(names.last(), Some(&"panda_hand"));
    assert_eq!(p.links[0].frame, LinkFrame::Base);
    assert_eq!(p.links[3].frame, LinkFrame::Joint(2));
    // link8 and the hand hang off joint 7 by fixed joints: 0.107 m out, the hand turned −45°.
    let hand = p.links.last().unwrap();
    assert_eq!(hand.frame, LinkFrame::Joint(6));
    assert!((hand.X_FL.translation - Vec3::new(0.0, 0.0, 0.107)).length() < 1e-12);
    assert!(
        matches!(&p.links[4].collision[0].geometry, LinkGeometry::Mesh { filename, .. } if filename.ends_with("link4.obj"))
    );
    assert!(panda_collision_mesh("package://meshes/collision/link4.obj").is_some());
    assert!(panda_collision_mesh("../../etc/passwd").is_none());
    assert_eq!(p.joints[0].velocity, 2.175);
    assert_eq!(p.joints[6].velocity, 2.61);
    // The frames are the joints' moving frames, then the tip.
    let q = [0.3, -0.5, 0.2, -2.0, 0.1, 1.8, 0.6];
    let frames = p.frames(&q);
    assert_eq!(frames.len(), 8);
    assert!(pose_error(&frames[7], &p.fk(&q)).0 < 1e-12);
    assert!(pose_error(&(frames[6] * p.X_LT), &p.fk(&q)).0 < 1e-12);
    assert_eq!(
        UR10.chain().joints[0].velocity,
        2.0 * std::f64::consts::PI / 3.0
    );
}

#[test]
fn link_shapes_must_have_positive_sizes() {
    let urdf = r#"<robot name="r">
      <link name="a"/>
      <link name="b"><collision><geometry><box size="0.1 -0.2 0.1"/></geometry></collision></link>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    let e = SerialChain::from_urdf("r.urdf", urdf, "a", "b").unwrap_err();
    assert!(
        e.to_string()
            .contains("link 'b': collision box size must be a positive number, got -0.2"),
        "{e}"
    );
    let ok = urdf
        .replace("-0.2", "0.2")
        .replace(r#"velocity="1""#, r#"velocity="0""#);
    let c = SerialChain::from_urdf("r.urdf", &ok, "a", "b").unwrap();
    assert_eq!(
        c.links[1].collision[0].geometry,
        LinkGeometry::Box {
            size: Vec3::new(0.1, 0.2, 0.1)
        }
    );
    assert_eq!(c.joints[0].velocity, DEFAULT_JOINT_VELOCITY);
}
