//! Joint-space planning, straight lines, timing and a grasp's whole motion for the Panda.

use graspkit_motion::cartesian::{LineSettings, straight_line};
use graspkit_motion::grasp::{GraspProblem, GraspQuery, MotionSettings, Stage};
use graspkit_motion::{
    ArmModel, PlanFailure, PlanSettings, Scratch, SweepBound, World, box_obstacle,
    plan_grasp_motion, plan_path, scenes, time_path, verify,
};
use graspkit_robot::IkOptions;
use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};

const HOME: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

fn hand() -> graspkit_gripper::Gripper {
    graspkit_gripper::builtin::builtin("panda-hand").expect("built in")
}

fn tabletop_world(seed: u64) -> World {
    let g = hand();
    let m = ArmModel::panda()
        .with_gripper(&g, &Pose::IDENTITY, &g.open_posture())
        .expect("the open posture");
    World::new(m, scenes::tabletop(5, seed))
}

fn free_configuration(world: &World, rng: &mut rand_chacha::ChaCha8Rng) -> Vec<f64> {
    let mut s = Scratch::default();
    loop {
        let q: Vec<f64> = world
            .model
            .chain
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        if !world.collides(&q, &mut s) {
            return q;
        }
    }
}

#[test]
fn random_tabletop_queries_are_solved_with_paths_free_at_1_mm() {
    let world = tabletop_world(1);
    let bound = SweepBound::new(&world.model);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let mut needed_trees = 0;
    for i in 0..30 {
        let (a, b) = (
            free_configuration(&world, &mut rng),
            free_configuration(&world, &mut rng),
        );
        let settings = PlanSettings {
            seed: i,
            ..PlanSettings::default()
        };
        let p = plan_path(&world, &bound, &a, &b, &settings).expect("solved");
        needed_trees += usize::from(p.iterations > 0);
        assert_eq!(p.waypoints.first(), Some(&a));
        assert_eq!(p.waypoints.last(), Some(&b));
        assert_eq!(verify(&world, &p.waypoints), None, "query {i}");
        // Same seed, same path.
        let again = plan_path(&world, &bound, &a, &b, &settings).expect("solved");
        assert_eq!(again.waypoints, p.waypoints);
    }
    assert!(needed_trees > 0, "every query was a straight segment");
}

#[test]
fn a_wall_across_the_straight_segment_makes_the_planner_go_around_it() {
    let g = hand();
    let m = ArmModel::panda()
        .with_gripper(&g, &Pose::IDENTITY, &g.open_posture())
        .expect("the open posture");
    let (mut a, mut b) = (HOME, HOME);
    a[0] = -1.2;
    b[0] = 1.2;
    let X_BT = m.chain.fk(&HOME);
    let wall = box_obstacle(
        "wall",
        Pose::from_translation(Vec3::new(X_BT.translation.x, 0.0, X_BT.translation.z + 0.1)),
        Vec3::new(0.4, 0.02, 0.5),
    );
    let world = World::new(m, vec![scenes::table(), wall]);
    let bound = SweepBound::new(&world.model);
    let p = plan_path(&world, &bound, &a, &b, &PlanSettings::default()).expect("solved");
    assert!(p.iterations > 0 && p.waypoints.len() > 2, "{p:?}");
    assert_eq!(verify(&world, &p.waypoints), None);
}

#[test]
fn bad_queries_are_refused_with_the_reason() {
    let world = tabletop_world(1);
    let bound = SweepBound::new(&world.model);
    let s = PlanSettings::default();
    let mut below = HOME;
    below[1] = 1.7; // the arm reaches down through the table
    assert!(matches!(
        plan_path(&world, &bound, &below, &HOME, &s),
        Err(PlanFailure::StartInCollision(h)) if h.second == "table" || h.first == "table"
    ));
    let mut out = HOME;
    out[3] = 0.5;
    assert!(matches!(
        plan_path(&world, &bound, &HOME, &out, &s),
        Err(PlanFailure::OutOfLimits { which: "goal", ref joint, .. }) if joint == "panda_joint4"
    ));
    assert!(matches!(
        plan_path(&world, &bound, &HOME[..6], &HOME, &s),
        Err(PlanFailure::WrongLength {
            got: 6,
            want: 7,
            ..
        })
    ));
    assert!(matches!(
        plan_path(&world, &bound, &HOME, &[f64::NAN; 7], &s),
        Err(PlanFailure::OutOfLimits { .. })
    ));
}

#[test]
fn a_single_segment_takes_the_trapezoid_or_triangle_time() {
    // Joint 1 moves 1 rad at v = 2 rad/s, a = 5 rad/s²: cruising, T = Δ/v + v/a = 0.9 s.
    let timed = time_path(&[vec![0.0, 0.0], vec![1.0, 0.0]], &[2.0, 2.0], &[5.0, 5.0]);
    assert!(
        (timed.duration() - 0.9).abs() < 1e-12,
        "{}",
        timed.duration()
    );
    // 0.5 rad never reaches 2 rad/s: T = 2 √(Δ/a).
    let timed = time_path(&[vec![0.0, 0.0], vec![0.5, 0.0]], &[2.0, 2.0], &[5.0, 5.0]);
    assert!((timed.duration() - 2.0 * 0.1f64.sqrt()).abs() < 1e-12);
    assert!((timed.sample(timed.duration() / 2.0)[0] - 0.25).abs() < 1e-12);
}

#[test]
fn timed_paths_stay_within_velocity_limits_and_pass_through_the_waypoints() {
    let path = vec![
        HOME.to_vec(),
        vec![0.5; 7],
        vec![-0.3, 0.2, 0.1, -1.0, 0.4, 2.0, 0.0],
    ];
    let v: Vec<f64> = ArmModel::panda()
        .chain
        .joints
        .iter()
        .map(|j| j.velocity)
        .collect();
    let a = vec![5.0; 7];
    let timed = time_path(&path, &v, &a);
    for p in &timed.points {
        assert_eq!(timed.sample(p.t), p.q);
    }
    let dt = 1e-4;
    let n = (timed.duration() / dt) as usize;
    for i in 0..n {
        let (q0, q1) = (
            timed.sample(i as f64 * dt),
            timed.sample((i + 1) as f64 * dt),
        );
        for k in 0..7 {
            let speed = (q1[k] - q0[k]).abs() / dt;
            assert!(
                speed <= v[k] * (1.0 + 1e-6),
                "joint {k} at {speed} rad/s > {}",
                v[k]
            );
        }
    }
}

#[test]
fn a_straight_line_keeps_the_tip_on_the_line() {
    let world = tabletop_world(1);
    let bound = SweepBound::new(&world.model);
    let X0 = world.model.chain.fk(&HOME);
    let goal = Pose::from_parts(X0.translation + Vec3::new(0.0, 0.0, 0.12), X0.rotation);
    let path = straight_line(&world, &bound, &HOME, &goal, &LineSettings::default()).expect("free");
    assert!(path.len() >= 24);
    for q in &path {
        let X = world.model.chain.fk(q);
        let d = X.translation - X0.translation;
        assert!(
            (d.x.hypot(d.y)) < 1e-6,
            "off the line by {}",
            d.x.hypot(d.y)
        );
        assert!(
            graspkit_robot::rotation_vector(X.rotation.inverse() * X0.rotation).length() < 1e-6
        );
    }
    let last = world.model.chain.fk(path.last().expect("end"));
    assert!((last.translation - goal.translation).length() < 1e-6);
}

/// The hand's posture with both fingers at `q` (metres from the centre).
fn closed(g: &graspkit_gripper::Gripper, q: f64) -> Vec<f64> {
    let mut p = g.open_posture();
    for (j, v) in g.joints().iter().zip(p.iter_mut()) {
        if j.name.starts_with("panda_finger_joint") {
            *v = q;
        }
    }
    p
}

/// A 4 × 4 × 10 cm box on the table and a grasp from above on its middle.
fn grasp_setup(
    extra: Vec<graspkit_motion::Obstacle>,
) -> (Vec<graspkit_motion::Obstacle>, Vec<f64>) {
    grasp_setup_at(0.0, extra)
}

/// The same with the box `gap` metres above the table.
fn grasp_setup_at(
    gap: f64,
    extra: Vec<graspkit_motion::Obstacle>,
) -> (Vec<graspkit_motion::Obstacle>, Vec<f64>) {
    let block = box_obstacle(
        "block",
        Pose::from_translation(Vec3::new(0.5, 0.0, 0.05 + gap)),
        Vec3::new(0.04, 0.04, 0.1),
    );
    let mut obstacles = vec![scenes::table(), block];
    obstacles.extend(extra);
    let g = hand();
    let X_BG = Pose::from_parts(
        Vec3::new(0.5, 0.0, 0.08),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    let X_BT = X_BG * g.X_EG().inverse();
    let chain = graspkit_robot::panda();
    let ik = graspkit_robot::solve(&chain, &X_BT, Some(&HOME), &IkOptions::default())
        .expect("reachable");
    (obstacles, ik.q)
}

#[test]
fn a_grasp_from_above_gets_transit_approach_and_lift() {
    a_grasp_from_above_gets_its_motion(0.0);
}

/// Regression: lines were checked with the grown bodies, so a box 1 mm above the table
/// (within the 2.5 mm growth) could not be lifted.
#[test]
fn a_box_a_millimetre_above_the_table_is_lifted_too() {
    a_grasp_from_above_gets_its_motion(1e-3);
}

fn a_grasp_from_above_gets_its_motion(gap: f64) {
    let (obstacles, q_grasp) = grasp_setup_at(gap, vec![]);
    let g = hand();
    let arm = ArmModel::panda();
    let problem = GraspProblem {
        arm: &arm,
        gripper: &g,
        X_TE: Pose::IDENTITY,
        obstacles: &obstacles,
        target: Some(1),
    };
    let query = GraspQuery {
        start: &HOME,
        q_grasp: &q_grasp,
        hand_open: &g.open_posture(),
        hand_closed: &closed(&g, 0.02),
        pregrasp_offset: 0.1,
        lift: Vec3::new(0.0, 0.0, 0.1),
    };
    let m = plan_grasp_motion(&problem, &query, &MotionSettings::default()).expect("a motion");
    assert_eq!(m.transit.first().map(Vec::as_slice), Some(&HOME[..]));
    assert_eq!(m.transit.last(), m.approach.first());
    assert_eq!(m.approach.last(), Some(&q_grasp));
    assert_eq!(m.lift.first(), Some(&q_grasp));
    let chain = &arm.chain;
    let (at_grasp, lifted) = (chain.fk(&q_grasp), chain.fk(m.lift.last().expect("end")));
    assert!(
        ((lifted.translation - at_grasp.translation) - Vec3::new(0.0, 0.0, 0.1)).length() < 1e-6
    );
    let pre = chain.fk(&m.approach[0]);
    assert!((pre.translation.z - at_grasp.translation.z - 0.1).abs() < 1e-6);
    assert!(m.timed.duration() > 0.0);
    assert_eq!(m.timed.points.last().map(|p| &p.q), m.lift.last());
}

/// Above the arm's links at the grasp (at 0.36 m link 6 already touches it), below them after a 15 cm lift.
const SHELF_Z: f64 = 0.42;

#[test]
fn a_shelf_over_the_block_stops_the_lift_and_says_what_it_hit() {
    let shelf = box_obstacle(
        "shelf",
        Pose::from_translation(Vec3::new(0.5, 0.0, SHELF_Z)),
        Vec3::new(0.05, 0.05, 0.01),
    );
    let (obstacles, q_grasp) = grasp_setup(vec![shelf]);
    let g = hand();
    let arm = ArmModel::panda();
    let problem = GraspProblem {
        arm: &arm,
        gripper: &g,
        X_TE: Pose::IDENTITY,
        obstacles: &obstacles,
        target: Some(1),
    };
    let query = GraspQuery {
        start: &HOME,
        q_grasp: &q_grasp,
        hand_open: &g.open_posture(),
        hand_closed: &closed(&g, 0.02),
        pregrasp_offset: 0.02,
        lift: Vec3::new(0.0, 0.0, 0.15),
    };
    let e = plan_grasp_motion(&problem, &query, &MotionSettings::default()).expect_err("blocked");
    assert_eq!(e.stage, Stage::Lift, "{e}");
    assert!(e.reason.contains("shelf"), "{e}");
}
