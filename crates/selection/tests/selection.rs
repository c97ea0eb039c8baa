//! Selection on a table and in clutter, with the Panda arm and hand.

use graspkit_gripper::builtin;
use graspkit_mechanics::collision::links_hitting_obstacles;
mod common;

use graspkit_selection::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use std::path::Path;

use common::GRASPS;

const CONFIG: &str = "
robot: {builtin: panda}
heuristics:
  - {type: joint_space_filter, margin: 0.05}
  - {type: collision_filter, pregrasp_offset: 0.10}
  - {type: euclidean_distance, weight: 1.0}
  - {type: roll_distance, weight: 0.2}
  - {type: pitch_distance, weight: 0.2}
  - {type: yaw_distance, weight: 0.2}
  - {type: orientation_change, weight: 1.0}
  - {type: quality, weight: 1.0}
mode: first_feasible
";

fn selector() -> Selector {
    let c = parse_config("select.yaml", CONFIG).unwrap();
    Selector::new(
        "select.yaml",
        &c,
        builtin::builtin("panda-hand").unwrap(),
        Path::new("."),
    )
    .unwrap()
}

fn scene(yaml: &str) -> Scene {
    let f: SceneFile = serde_saphyr::from_str(yaml).unwrap();
    Scene::build(&f, Path::new(".")).unwrap()
}

/// The box standing on a table top at z = 0, 55 cm in front of the arm.
fn on_table() -> Pose {
    Pose::from_translation(Vec3::new(0.55, 0.0, 0.06))
}

const TABLE: &str = "
objects:
  - {name: table, type: box, size: {x: 1.2, y: 1.2, z: 0.04}, pose: {position: {x: 0.55, y: 0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
";

fn check_feasible(s: &Selector, sel: &Selection, scene: &Scene) {
    let best = sel.best().expect("a feasible grasp");
    let Verdict::Feasible { arm_joints, .. } = &best.verdict else {
        unreachable!()
    };
    assert!(s.arm.within_limits(arm_joints, 0.05 - 1e-12));
    let reached = s.arm.fk(arm_joints);
    let (dp, dr) = graspkit_robot::pose_distance(&reached, &s.tip_target(&best.X_BG));
    assert!(dp < 1e-6 && dr < 1e-5, "{dp} m, {dr} rad");
    let g = &s.gripper;
    assert!(links_hitting_obstacles(g, &best.X_BG, &g.open_posture(), &scene.obstacles).is_empty());
    // Everything ranked above it was rejected, with a reason.
    for r in sel
        .ranked
        .iter()
        .take_while(|r| r.grasp_id != best.grasp_id)
    {
        match &r.verdict {
            Verdict::Rejected { reason, .. } => assert!(!reason.is_empty()),
            v => panic!("ranked above the answer but {v:?}"),
        }
    }
    // Ranked by cost, and the contributions add up.
    assert!(sel.ranked.windows(2).all(|w| w[0].cost <= w[1].cost));
    for r in &sel.ranked {
        let sum: f64 = r.contributions.iter().map(|c| c.1).sum();
        assert!((sum - r.cost).abs() < 1e-12);
        assert_eq!(r.contributions.len(), 6);
    }
}

#[test]
fn on_a_table_the_chosen_grasp_is_reachable_and_free() {
    let s = selector();
    let table = scene(TABLE);
    let sel = s.select(&Request {
        grasps: &GRASPS,
        X_BO: on_table(),
        reference: None,
        scene: &table,
        target: None,
        top: 1,
    });
    check_feasible(&s, &sel, &table);
    // With every grasp checked, none approaching from under the table top survives.
    let every = Selector {
        mode: Mode::Best,
        ..selector()
    };
    let all = every.select(&Request {
        grasps: &GRASPS,
        X_BO: on_table(),
        reference: None,
        scene: &table,
        target: None,
        top: usize::MAX,
    });
    let mut from_below = 0;
    for r in &all.ranked {
        let approach = r.X_BG.rotation * Vec3::Z;
        if approach.z > 0.9 {
            from_below += 1;
            assert!(
                !matches!(r.verdict, Verdict::Feasible { .. }),
                "a grasp from below passed"
            );
        }
    }
    assert!(
        all.ranked
            .iter()
            .all(|r| r.verdict != Verdict::NotEvaluated)
    );
    let _ = from_below;
}

#[test]
fn in_clutter_first_feasible_explains_the_rejections() {
    let s = selector();
    let mut yaml = TABLE.to_string();
    // Four 10 cm tall neighbours 12 cm away on each side: only grasps from above fit.
    for (i, (x, y)) in [(0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]
        .iter()
        .enumerate()
    {
        yaml.push_str(&format!(
            "  - {{name: neighbour{i}, type: box, size: {{x: 0.06, y: 0.06, z: 0.10}}, pose: {{position: {{x: {}, y: {}, z: 0.05}}, orientation: {{x: 0, y: 0, z: 0, w: 1}}}}}}\n",
            0.55 + x,
            y
        ));
    }
    let clutter = scene(&yaml);
    assert_eq!(clutter.obstacles.len(), 5);
    // The reference asks for a horizontal approach from the robot's side (z of G along +x),
    // which the neighbours block: those grasps rank first and must be explained.
    let side = Pose::from_parts(
        on_table().translation,
        graspkit_spatial::Rotation::from_rotation_arc(Vec3::Z, Vec3::X),
    );
    let sel = s.select(&Request {
        grasps: &GRASPS,
        X_BO: on_table(),
        reference: Some(side),
        scene: &clutter,
        target: None,
        top: 1,
    });
    let rejected: Vec<&String> = sel
        .ranked
        .iter()
        .filter_map(|r| match &r.verdict {
            Verdict::Rejected { reason, .. } => Some(reason),
            _ => None,
        })
        .collect();
    assert!(
        !rejected.is_empty(),
        "clutter should reject the easiest grasps"
    );
    assert!(
        rejected.iter().any(|r| r.contains("neighbour")),
        "{rejected:?}"
    );
    check_feasible(&s, &sel, &clutter);
}

#[test]
fn an_object_out_of_reach_gets_ik_rejections_only() {
    let s = selector();
    let empty = Scene::empty();
    let far = Pose::from_translation(Vec3::new(2.5, 0.0, 0.3));
    let sel = s.select(&Request {
        grasps: &GRASPS,
        X_BO: far,
        reference: None,
        scene: &empty,
        target: None,
        top: 3,
    });
    assert!(sel.best().is_none());
    assert!(sel.ranked.iter().all(|r| matches!(
        r.verdict,
        Verdict::Rejected {
            filter: "joint_space_filter",
            ..
        }
    )));
}

#[test]
fn bad_configurations_name_the_place() {
    for (text, what) in [
        ("robot: {builtin: kuka}\nheuristics: []\n", "robot.builtin"),
        (
            "robot: {builtin: panda}\nheuristics: [{type: teleport, weight: 1}]\n",
            "select.yaml: YAML",
        ),
        (
            "robot: {builtin: panda}\nheuristics: [{type: joint_space_filter, margin: -1}]\n",
            "heuristics[0] (joint_space_filter)",
        ),
        (
            "robot: {builtin: panda}\ncurrent_joints: [0, 1]\nheuristics: []\n",
            "current_joints",
        ),
    ] {
        let e = parse_config("select.yaml", text)
            .and_then(|c| {
                Selector::new(
                    "select.yaml",
                    &c,
                    builtin::builtin("panda-hand").unwrap(),
                    Path::new("."),
                )
                .map(|_| ())
            })
            .unwrap_err()
            .to_string();
        assert!(e.contains(what), "expected '{what}' in {e}");
    }
    // A box without its size is refused by the reader (the type says which fields it has);
    // one with a bad size by the builder, naming the object.
    let pose = "pose: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}";
    let missing = serde_saphyr::from_str::<SceneFile>(&format!(
        "objects: [{{name: wall, type: box, {pose}}}]"
    ))
    .unwrap_err()
    .to_string();
    assert!(missing.contains("missing field `size`"), "{missing}");
    let bad_scene: SceneFile = serde_saphyr::from_str(&format!(
        "objects: [{{name: wall, type: box, size: {{x: 0.1, y: -1, z: 0.1}}, {pose}}}]"
    ))
    .unwrap();
    let e = Scene::build(&bad_scene, Path::new(".")).err().unwrap();
    assert_eq!(e.object, "wall");
    assert!(
        e.to_string()
            .contains("wall: size.y must be a positive number"),
        "{e}"
    );
}
