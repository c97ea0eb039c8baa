//! One selection decision among 150 stored Panda-hand grasps with the Panda IK filter, the
//! collision filter (a table) and every scorer; and first feasible with the motion-plan
//! filter among 400 grasps in clutter: `cargo bench -p graspkit-selection --bench select`.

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
    planned(150, 64)
}

fn planned(n: usize, restarts: u64) -> Vec<graspkit_grasp_file::GraspRecord> {
    let g = builtin::builtin("panda-hand").unwrap();
    let object = PlanObject::new("box", shapes::cuboid(Vec3::new(0.05, 0.06, 0.12)));
    let frame = object.frame(0.5, 8);
    let ctx = PlanContext::new(&object, &g, frame, &ContactChoice::All).unwrap();
    let report = plan(
        &Antipodal {
            options: AntipodalOptions::default(),
        },
        &ctx,
        &Budget::new(restarts, Some(n)),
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
    selector_with(mode, "")
}

fn selector_with(mode: &str, extra_filter: &str) -> Selector {
    let text = format!(
        "robot: {{builtin: panda}}
heuristics:
  - {{type: joint_space_filter, margin: 0.05}}
  - {{type: collision_filter, pregrasp_offset: 0.10}}
{extra_filter}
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

/// The 5 × 6 × 12 cm box at a random place on the table among five random neighbours
/// (boxes and cylinders 4–10 cm across, 5–25 cm tall, 10–25 cm from it), the box in the
/// scene as `box`.
fn clutter(seed: u64) -> (Pose, Scene) {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let c = Vec3::new(
        rng.random_range(0.45..0.6),
        rng.random_range(-0.15..0.15),
        0.06,
    );
    let pose = |p: Vec3| {
        format!(
            "{{position: {{x: {}, y: {}, z: {}}}, orientation: {{x: 0, y: 0, z: 0, w: 1}}}}",
            p.x, p.y, p.z
        )
    };
    let mut yaml = format!(
        "objects:\n  - {{name: table, type: box, size: {{x: 1.2, y: 1.2, z: 0.04}}, pose: {}}}\n  - {{name: box, type: box, size: {{x: 0.05, y: 0.06, z: 0.12}}, pose: {}}}\n",
        pose(Vec3::new(0.55, 0.0, -0.02)),
        pose(c)
    );
    let mut placed: Vec<Vec3> = vec![c];
    while placed.len() < 6 {
        let a = rng.random_range(0.0..std::f64::consts::TAU);
        let r = rng.random_range(0.1..0.25);
        let p = c + Vec3::new(r * a.cos(), r * a.sin(), 0.0);
        if placed.iter().any(|q| (*q - p).length() < 0.09) {
            continue;
        }
        let h = rng.random_range(0.05..0.25);
        let at = pose(Vec3::new(p.x, p.y, h / 2.0));
        let name = format!("neighbour{}", placed.len());
        yaml.push_str(&if rng.random_bool(0.5) {
            format!(
                "  - {{name: {name}, type: box, size: {{x: {}, y: {}, z: {h}}}, pose: {at}}}\n",
                rng.random_range(0.04..0.1),
                rng.random_range(0.04..0.1)
            )
        } else {
            format!(
                "  - {{name: {name}, type: cylinder, radius: {}, height: {h}, pose: {at}}}\n",
                rng.random_range(0.02..0.05)
            )
        });
        placed.push(p);
    }
    let f: SceneFile = serde_saphyr::from_str(&yaml).unwrap();
    (
        Pose::from_translation(c),
        Scene::build(&f, Path::new(".")).unwrap(),
    )
}

/// First feasible among 400 grasps in 16 cluttered scenes in turn: up to a collision-free
/// arm motion (transit, approach, lift), and, as the baseline, up to the hand's collision
/// filter only.
#[divan::bench(args = ["hand_collision", "arm_motion"], sample_count = 48, sample_size = 1)]
fn first_feasible_in_clutter_among_400(bencher: divan::Bencher, upto: &str) {
    let gs = planned(400, 256);
    assert_eq!(gs.len(), 400);
    let motion = "  - {type: motion_plan_filter, pregrasp_offset: 0.10, lift: {x: 0, y: 0, z: 0.10}, time_limit: 0.5}\n";
    let s = selector_with(
        "first_feasible",
        if upto == "arm_motion" { motion } else { "" },
    );
    let scenes: Vec<(Pose, Scene)> = (0..16).map(clutter).collect();
    let solved = scenes
        .iter()
        .filter(|(X_BO, scene)| {
            s.select(&Request {
                grasps: &gs,
                X_BO: *X_BO,
                reference: None,
                scene,
                target: scene.index_of("box"),
                top: 1,
            })
            .best()
            .is_some()
        })
        .count();
    // Every scene has a feasible grasp both ways (measured: 16 of 16), so the time is a
    // decision, not a search that ran dry.
    assert_eq!(solved, scenes.len(), "{upto}");
    let mut k = 0;
    bencher.bench_local(|| {
        k = (k + 1) % scenes.len();
        let (X_BO, scene) = &scenes[k];
        s.select(&Request {
            grasps: &gs,
            X_BO: *X_BO,
            reference: None,
            scene,
            target: scene.index_of("box"),
            top: 1,
        })
        .best()
        .map(|r| r.grasp_id)
    });
}
