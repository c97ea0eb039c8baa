//! One selection decision among 150 stored Panda-hand grasps with the Panda IK filter, the
//! collision filter (a table) and every scorer: `cargo bench -p graspkit-selection --bench select`.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin;
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::*;
use graspkit_selection::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use std::path::Path;

fn main() {
    divan::main();
}

fn grasps() -> Vec<graspkit_grasp_file::GraspRecord> {
    let g = builtin::builtin("panda-hand").unwrap();
    let object = PlanObject::new("box", shapes::cuboid(Vec3::new(0.05, 0.06, 0.12)));
    let frame = object.frame(0.5, 8);
    let ctx = PlanContext::new(&object, &g, frame, &ContactChoice::Mixed).unwrap();
    let report = plan(
        &Antipodal {
            options: AntipodalOptions::default(),
        },
        &ctx,
        &Budget {
            restarts: 64,
            grasps: Some(150),
            time_limit: None,
            keep_without_force_closure: false,
            min_epsilon: 0.0,
        },
        1,
        &RelevanceOptions {
            half_turn_symmetric: true,
            ..Default::default()
        },
        &|_| {},
    );
    records::grasp_file(&object, "box.stl", 1.0, &g, &frame, &report.grasps).grasps
}

fn selector(mode: &str) -> Selector {
    let text = format!(
        "robot: {{builtin: panda}}
heuristics:
  - {{type: joint_space_filter, margin: 0.05}}
  - {{type: collision_filter, pregrasp_offset: 0.10}}
  - {{type: euclidean_distance, weight: 1.0}}
  - {{type: depth_distance, weight: 0.5}}
  - {{type: roll_distance, weight: 0.2}}
  - {{type: pitch_distance, weight: 0.2}}
  - {{type: yaw_distance, weight: 0.2}}
  - {{type: grasp_energy, weight: 1.0}}
  - {{type: orientation_change, weight: 1.0}}
  - {{type: quality, weight: 1.0}}
mode: {mode}
"
    );
    let c = parse_config("bench", &text).unwrap();
    Selector::new(
        "bench",
        &c,
        builtin::builtin("panda-hand").unwrap(),
        Path::new("."),
    )
    .unwrap()
}

fn table() -> Scene {
    let f: SceneFile = serde_saphyr::from_str(
        "objects: [{name: table, type: box, size: {x: 1.2, y: 1.2, z: 0.04}, pose: {position: {x: 0.55, y: 0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}}]",
    )
    .unwrap();
    Scene::build(&f, Path::new(".")).unwrap()
}

#[divan::bench(args = ["first_feasible", "best"])]
fn select_among_150(bencher: divan::Bencher, mode: &str) {
    let gs = grasps();
    assert_eq!(gs.len(), 150);
    let s = selector(mode);
    let scene = table();
    let mut k = 0u32;
    bencher.bench_local(|| {
        // The object seen at a slightly different place each time.
        k = k.wrapping_add(1);
        let dx = 0.01 * ((k % 11) as f64 - 5.0);
        let X_BO =
            Pose::from_translation(Vec3::new(0.55 + dx, 0.02 * ((k % 5) as f64 - 2.0), 0.06));
        s.select(&Request {
            grasps: &gs,
            X_BO,
            reference: None,
            scene: &scene,
            target: None,
            top: 5,
        })
        .best()
        .map(|r| r.grasp_id)
    });
}
