//! The motion-plan filter: first feasible grasp with a collision-free arm motion, for the
//! Panda and its hand, with the object itself in the scene.

use graspkit_gripper::builtin;
use graspkit_motion::{ArmModel, World, verify};
mod common;

use graspkit_selection::*;
use graspkit_spatial::{Pose, Vec3};
use std::path::Path;

use common::GRASPS;

fn config(lift_z: f64) -> String {
    config_with(lift_z, 5.0)
}

fn config_with(lift_z: f64, total: f64) -> String {
    format!(
        "
robot: {{builtin: panda}}
heuristics:
  - {{type: joint_space_filter, margin: 0.05}}
  - {{type: collision_filter, pregrasp_offset: 0.10}}
  - {{type: motion_plan_filter, pregrasp_offset: 0.10, lift: {{x: 0, y: 0, z: {lift_z}}}, time_limit: 1.0, total_time_limit: {total}}}
  - {{type: euclidean_distance, weight: 1.0}}
  - {{type: orientation_change, weight: 1.0}}
mode: first_feasible
"
    )
}

fn selector(yaml: &str) -> Selector {
    let c = parse_config("select.yaml", yaml).unwrap();
    Selector::new(
        "select.yaml",
        &c,
        builtin::builtin("panda-hand").unwrap(),
        Path::new("."),
    )
    .unwrap()
}

/// The table, the box itself (`box`, at `X_BO`) and `extra` scene lines.
fn scene(extra: &str) -> Scene {
    let yaml = format!(
        "
objects:
  - {{name: table, type: box, size: {{x: 1.2, y: 1.2, z: 0.04}}, pose: {{position: {{x: 0.55, y: 0, z: -0.02}}, orientation: {{x: 0, y: 0, z: 0, w: 1}}}}}}
  - {{name: box, type: box, size: {{x: 0.05, y: 0.06, z: 0.12}}, pose: {{position: {{x: 0.55, y: 0, z: 0.06}}, orientation: {{x: 0, y: 0, z: 0, w: 1}}}}}}
{extra}"
    );
    let f: SceneFile = serde_saphyr::from_str(&yaml).unwrap();
    Scene::build(&f, Path::new(".")).unwrap()
}

fn X_BO() -> Pose {
    Pose::from_translation(Vec3::new(0.55, 0.0, 0.06))
}

fn request<'a>(scene: &'a Scene, target: Option<usize>) -> Request<'a> {
    Request {
        grasps: &GRASPS,
        X_BO: X_BO(),
        reference: None,
        scene,
        target,
        top: 1,
    }
}

#[test]
fn the_first_feasible_grasp_comes_with_a_motion_that_rechecks_free() {
    let s = selector(&config(0.1));
    let sc = scene("");
    let target = sc.index_of("box");
    let sel = s.select(&request(&sc, target));
    let best = sel.best().expect("a feasible grasp");
    let Verdict::Feasible { arm_joints, motion } = &best.verdict else {
        unreachable!()
    };
    let m = motion.as_ref().expect("the motion");
    assert_eq!(m.transit[0], s.current);
    assert_eq!(m.approach.last(), Some(arm_joints));
    assert_eq!(m.lift.first(), Some(arm_joints));
    let (at, lifted) = (s.arm.fk(arm_joints), s.arm.fk(m.lift.last().unwrap()));
    assert!((lifted.translation - at.translation - Vec3::new(0.0, 0.0, 0.1)).length() < 1e-6);
    // The transit re-checked here, independently, against the whole scene (the box too)
    // with the hand open.
    let g = &s.gripper;
    let arm = ArmModel::panda()
        .with_gripper(g, &s.X_TE, &g.open_posture())
        .unwrap();
    let world = World::new(arm, sc.motion.clone());
    assert_eq!(verify(&world, &m.transit), None);
    assert!(m.timed.duration() > 0.0);
}

#[test]
fn without_naming_the_target_the_hand_touching_the_box_is_a_collision() {
    let s = selector(&config(0.1));
    let sc = scene("");
    let sel = s.select(&request(&sc, None));
    assert!(sel.best().is_none());
    assert!(sel.ranked.iter().any(|r| matches!(
        &r.verdict,
        Verdict::Rejected { filter: "collision_filter", reason } if reason.contains("box")
    )));
}

#[test]
fn a_ceiling_over_the_box_rejects_lifts_and_names_it() {
    let s = selector(&config(0.3));
    let sc = scene(
        "  - {name: ceiling, type: box, size: {x: 0.12, y: 0.12, z: 0.01}, pose: {position: {x: 0.55, y: 0, z: 0.36}, orientation: {x: 0, y: 0, z: 0, w: 1}}}\n",
    );
    let sel = s.select(&Request {
        top: 40,
        ..request(&sc, sc.index_of("box"))
    });
    let reasons: Vec<&str> = sel
        .ranked
        .iter()
        .filter_map(|r| match &r.verdict {
            Verdict::Rejected {
                filter: "motion_plan_filter",
                reason,
            } => Some(reason.as_str()),
            _ => None,
        })
        .collect();
    assert!(
        reasons
            .iter()
            .any(|r| r.starts_with("lift:") && r.contains("ceiling")),
        "{reasons:?}"
    );
}

#[test]
fn motion_settings_out_of_range_are_refused() {
    for bad in [
        "time_limit: 0",
        "time_limit: 100",
        "pregrasp_offset: -0.1",
        "total_time_limit: 0",
        "total_time_limit: 1000",
        "total_time_limit: 1e308",
    ] {
        let yaml = format!(
            "robot: {{builtin: panda}}\nheuristics:\n  - {{type: motion_plan_filter, {bad}}}\n"
        );
        let e = parse_config("select.yaml", &yaml).expect_err(bad);
        assert!(e.place.contains("motion_plan_filter"), "{bad}: {e}");
    }
    // The YAML reader refuses non-finite numbers before the checks do.
    let nan = "robot: {builtin: panda}\nheuristics:\n  - {type: motion_plan_filter, lift: {x: .nan, y: 0, z: 0.1}}\n";
    assert!(parse_config("select.yaml", nan).is_err());
}

#[test]
fn a_selection_stops_planning_motions_when_its_budget_is_spent() {
    // A microsecond for every motion together: the first grasp that reaches the filter
    // spends it, and every later one is rejected for that reason, not planned.
    let s = selector(&config_with(0.1, 1e-6).replace("first_feasible", "best"));
    let sc = scene("");
    let sel = s.select(&Request {
        top: 40,
        ..request(&sc, sc.index_of("box"))
    });
    let motion: Vec<&Verdict> = sel
        .ranked
        .iter()
        .map(|r| &r.verdict)
        .filter(|v| match v {
            Verdict::Feasible { motion, .. } => motion.is_some(),
            Verdict::Rejected { filter, .. } => *filter == "motion_plan_filter",
            Verdict::NotEvaluated => false,
        })
        .collect();
    assert!(motion.len() >= 2, "{motion:?}");
    assert!(motion[1..].iter().all(|v| matches!(v,
        Verdict::Rejected { reason, .. } if reason.contains("motion-planning budget (0.000001 s, total_time_limit) is spent"))),
        "{motion:?}");
}

#[test]
fn a_urdf_arm_gets_its_collision_meshes_from_beside_the_urdf() {
    // The Panda's URDF and meshes as files: the same bodies as the built-in model.
    let urdf =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robot/assets/franka_panda/panda.urdf");
    let yaml = format!(
        "robot: {{urdf: {}, base_link: panda_link0, tip_link: panda_hand}}\nheuristics:\n  - {{type: motion_plan_filter}}\n",
        urdf.display()
    );
    let s = selector(&yaml);
    let from_files = s
        .arm_model
        .as_ref()
        .expect("a motion filter builds the arm model");
    let built_in = ArmModel::panda();
    let names = |m: &ArmModel| {
        m.bodies
            .iter()
            .map(|b| (b.name.clone(), b.frame))
            .collect::<Vec<_>>()
    };
    assert_eq!(names(from_files), names(&built_in));
    // A URDF whose meshes are missing is refused, naming the mesh.
    let dir = std::env::temp_dir().join(format!("graspkit-urdf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("panda.urdf"), graspkit_robot::PANDA_URDF).unwrap();
    let c = parse_config(
        "select.yaml",
        &yaml.replace(&urdf.display().to_string(), "panda.urdf"),
    )
    .unwrap();
    let e = Selector::new(
        "select.yaml",
        &c,
        builtin::builtin("panda-hand").unwrap(),
        &dir,
    )
    .err()
    .expect("no meshes beside the URDF");
    assert!(e.to_string().contains("link0.obj"), "{e}");
}
