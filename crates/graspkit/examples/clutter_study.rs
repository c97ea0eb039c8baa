//! The Velvet paper's clutter experiment (§IV, Table II, Fig. 8) in simulation: the Velvet
//! gripper on a Franka Panda (the paper's arm differs; the Panda's geometry is what
//! graspkit ships), five objects (ball, box, cylinder, bottle, an irregular mesh), 400
//! planned grasps per object and flavour (pinch, envelope, and mixed: 200 of each; ranked by
//! energy without a force-closure filter, as the paper), and for
//! every grasp, feasibility up to a collision-free arm motion (IK, the hand against the
//! scene, transit, approach and lift: the selection cascade's filters). Scenes: each object
//! alone on the table at 3 placements; 15 random scenes with all five, cleared one object
//! at a time (5, 4, 3, 2 objects: 60 scenes). Prints Table II (feasible grasps per object,
//! mean ± std, by clutter level and flavour), a per-object table, the first-feasible
//! decision time per scene, and writes Fig. 8's boxplots as an SVG.
//!
//! `cargo run --release -p graspkit --example clutter_study [--quick] [--svg FILE]`
//! (`--quick`: 3 clutter scenes and 100 grasps per flavour, for a look in a minute.)

mod common;

use graspkit::plan::plan_prepared;
use graspkit::plan_request::PlanRequest;
use graspkit_geometry::{Mesh, MeshError};
use graspkit_grasp_file::GraspRecord;
use graspkit_gripper::Gripper;
use graspkit_planner::PlanObject;
use graspkit_selection::{Request, Scene, SceneFile, SceneObject, Selector, Verdict, parse_config};
use graspkit_spatial::{PoseJson, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

const FLAVOURS: [&str; 3] = ["pinch", "envelope", "mixed"];

struct StudyObject {
    name: &'static str,
    plan: PlanObject,
    /// Horizontal radius about the frame's z axis, and the height of the frame above the
    /// lowest point (the object stands on the table there).
    radius: f64,
    lift: f64,
}

fn study_objects() -> Vec<StudyObject> {
    let meshes = common::study_meshes();
    meshes
        .into_iter()
        .map(|(name, mesh)| {
            let (lo, _) = mesh.bounding_box();
            let radius = mesh
                .vertices()
                .iter()
                .map(|v| v.x.hypot(v.y))
                .fold(0.0, f64::max);
            StudyObject {
                name,
                lift: -lo.z,
                radius,
                plan: PlanObject::new(name, mesh),
            }
        })
        .collect()
}

/// `n` Velvet grasps of `object` with the contact set `contacts`, ids from `first_id`.
fn planned(object: &PlanObject, contacts: &str, n: usize, first_id: u64) -> Vec<GraspRecord> {
    let mut req = PlanRequest::new(
        format!("{}.stl", object.name),
        graspkit::GripperRef::named("velvet"),
    );
    req.planner.contacts = Some(contacts.to_string());
    // As the paper: every grasp with E ≤ E_max, ranked by energy, no force-closure filter.
    req.quality.rank = graspkit::Rank::Energy;
    req.budget.grasps = n;
    let out = plan_prepared(&req, object, &|_| {}).expect("planning");
    out.file
        .grasps
        .into_iter()
        .enumerate()
        .map(|(i, mut g)| {
            g.id = first_id + i as u64;
            g
        })
        .collect()
}

/// Objects `present` at random places on the table (not overlapping), seeded.
fn placements(
    objects: &[StudyObject],
    present: &[usize],
    rng: &mut rand_chacha::ChaCha8Rng,
) -> Vec<(usize, PoseJson)> {
    'again: loop {
        let mut out: Vec<(usize, Vec3, PoseJson)> = Vec::new();
        for &i in present {
            let mut tries = 0;
            let c = loop {
                tries += 1;
                if tries > 200 {
                    continue 'again;
                }
                let c = Vec3::new(
                    rng.random_range(0.4..0.7),
                    rng.random_range(-0.25..0.25),
                    objects[i].lift,
                );
                let clear = out.iter().all(|(j, p, _)| {
                    (p.truncate() - c.truncate()).length()
                        > objects[i].radius + objects[*j].radius + 0.04
                });
                if clear {
                    break c;
                }
            };
            let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
            let pose =
                graspkit_spatial::Pose::from_parts(c, Rotation::from_axis_angle(Vec3::Z, yaw));
            out.push((i, c, pose.into()));
        }
        return out.into_iter().map(|(i, _, p)| (i, p)).collect();
    }
}

/// The table and the placed objects as a scene (objects named as in the study).
fn scene(objects: &[StudyObject], placed: &[(usize, PoseJson)]) -> Scene {
    let table = SceneObject::Box {
        name: Some("table".into()),
        pose: graspkit_spatial::Pose::from_translation(Vec3::new(0.55, 0.0, -0.02)).into(),
        size: Vec3::new(1.2, 1.2, 0.04).into(),
    };
    let mut file = SceneFile {
        objects: vec![table],
    };
    for &(i, pose) in placed {
        file.objects.push(SceneObject::Mesh {
            name: Some(objects[i].name.into()),
            pose,
            path: objects[i].name.into(),
            scale: None,
        });
    }
    let load = |name: &str| -> Result<Mesh, MeshError> {
        let o = objects
            .iter()
            .find(|o| o.name == name)
            .expect("a study object");
        Ok(o.plan.mesh.clone())
    };
    Scene::build_with(&file, &load).expect("the study's scenes are valid")
}

fn selector(velvet: &Gripper, mode: &str) -> Selector {
    let yaml = format!(
        "robot: {{builtin: panda}}
heuristics:
  - {{type: joint_space_filter, margin: 0.02}}
  - {{type: collision_filter, pregrasp_offset: 0.10}}
  - {{type: motion_plan_filter, pregrasp_offset: 0.10, lift: {{x: 0, y: 0, z: 0.10}}, time_limit: 0.5}}
  - {{type: euclidean_distance, weight: 1.0}}
  - {{type: orientation_change, weight: 1.0}}
mode: {mode}
"
    );
    let c = parse_config("clutter_study", &yaml).expect("the study's configuration");
    Selector::new("clutter_study", &c, velvet.clone(), Path::new(".")).expect("the selector")
}

/// One evaluation: the object `target` in a scene at `level` objects.
struct Task {
    level: usize,
    object: usize,
    placed: Vec<(usize, PoseJson)>,
}

/// grasps[object][flavour]: pinch, envelope, and mixed (the planner's equal union of the
/// two sets, half of each).
fn plan_all(objects: &[StudyObject], per_flavour: usize) -> Vec<Vec<Vec<GraspRecord>>> {
    objects
        .iter()
        .map(|o| {
            let pinch = planned(&o.plan, "pinch", per_flavour, 0);
            let envelope = planned(&o.plan, "envelope", per_flavour, 100_000);
            let mixed = planned(&o.plan, "mixed", per_flavour, 200_000);
            eprintln!(
                "{}: {} pinch, {} envelope, {} mixed grasps",
                o.name,
                pinch.len(),
                envelope.len(),
                mixed.len()
            );
            vec![pinch, envelope, mixed]
        })
        .collect()
}

/// The isolated placements (3 per object) and `scenes` cluttered scenes cleared one object
/// at a time: every (scene, object) pair to evaluate, and the cluttered scenes.
fn scenes_and_tasks(
    objects: &[StudyObject],
    scenes: usize,
) -> (Vec<Task>, Vec<Vec<(usize, PoseJson)>>) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2012);
    let mut tasks = Vec::new();
    for object in 0..objects.len() {
        for _ in 0..3 {
            let placed = placements(objects, &[object], &mut rng);
            tasks.push(Task {
                level: 1,
                object,
                placed,
            });
        }
    }
    let mut clutter_scenes = Vec::new();
    for _ in 0..scenes {
        let mut present: Vec<usize> = (0..objects.len()).collect();
        let mut placed = placements(objects, &present, &mut rng);
        while present.len() >= 2 {
            for &object in &present {
                tasks.push(Task {
                    level: present.len(),
                    object,
                    placed: placed.clone(),
                });
            }
            clutter_scenes.push(placed.clone());
            let gone = present.remove(rng.random_range(0..present.len()));
            placed.retain(|(i, _)| *i != gone);
        }
    }
    (tasks, clutter_scenes)
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, var.sqrt())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let svg = args
        .iter()
        .position(|a| a == "--svg")
        .and_then(|i| args.get(i + 1))
        .cloned()
        .unwrap_or_else(|| "target/clutter_fig8.svg".into());
    let (per_flavour, scenes) = if quick { (100, 3) } else { (400, 15) };
    let velvet = graspkit_gripper::builtin::builtin("velvet").expect("built in");
    let objects = study_objects();
    let began = Instant::now();
    let grasps = plan_all(&objects, per_flavour);
    eprintln!("planned in {:.1} s", began.elapsed().as_secs_f64());
    let (tasks, clutter_scenes) = scenes_and_tasks(&objects, scenes);
    let best = selector(&velvet, "best");
    let began = Instant::now();
    // counts[task][flavour], and why the others failed: reasons[task][flavour][stage]
    let evaluated: Vec<([usize; 3], [[usize; STAGES.len()]; 3])> = tasks
        .par_iter()
        .map(|t| {
            let sc = scene(&objects, &t.placed);
            let target = sc.index_of(objects[t.object].name);
            let X_BO = t
                .placed
                .iter()
                .find(|(i, _)| *i == t.object)
                .map(|(_, p)| graspkit_spatial::Pose::try_from(*p).expect("a pose"))
                .expect("placed");
            let mut out = [0; 3];
            let mut why = [[0; STAGES.len()]; 3];
            for (f, slot) in out.iter_mut().enumerate() {
                let gs = &grasps[t.object][f];
                let sel = best.select(&Request {
                    grasps: gs,
                    X_BO,
                    reference: None,
                    scene: &sc,
                    target,
                    top: gs.len(),
                });
                *slot = sel
                    .ranked
                    .iter()
                    .filter(|r| matches!(r.verdict, Verdict::Feasible { .. }))
                    .count();
                for r in &sel.ranked {
                    if let Verdict::Rejected { filter, reason } = &r.verdict {
                        why[f][stage(filter, reason)] += 1;
                    }
                }
            }
            (out, why)
        })
        .collect();
    let counts: Vec<[usize; 3]> = evaluated.iter().map(|e| e.0).collect();
    let reasons: Vec<[[usize; STAGES.len()]; 3]> = evaluated.iter().map(|e| e.1).collect();
    eprintln!(
        "{} evaluations of every grasp in {:.1} s",
        tasks.len() * 3,
        began.elapsed().as_secs_f64()
    );
    print_tables(&objects, &tasks, &counts, per_flavour);
    print_reasons(&tasks, &reasons);
    first_feasible_times(&objects, &grasps, &clutter_scenes, &velvet);
    let title = format!(
        "Fig. 8: feasible grasps per isolated object (3 placements; of {per_flavour} per flavour; Velvet on a Panda)"
    );
    std::fs::write(&svg, fig8(&objects, &tasks, &counts, &title, |l| l == 1))
        .expect("write the figure");
    let cluttered = svg.replace(".svg", "-clutter.svg");
    let title = format!(
        "Feasible grasps per object in clutter (2-5 objects, 60 scenes; of {per_flavour} per flavour)"
    );
    std::fs::write(
        &cluttered,
        fig8(&objects, &tasks, &counts, &title, |l| l >= 2),
    )
    .expect("write the figure");
    eprintln!("Fig. 8 written to {svg}, the same for the cluttered scenes to {cluttered}");
}

/// Where rejected grasps were stopped.
const STAGES: [&str; 6] = [
    "IK",
    "hand collision",
    "arm at the grasp",
    "approach",
    "lift",
    "transit",
];

fn stage(filter: &str, reason: &str) -> usize {
    match filter {
        "joint_space_filter" => 0,
        "collision_filter" => 1,
        _ => match reason.split(':').next().unwrap_or("") {
            "grasp" => 2,
            "approach" => 3,
            "lift" => 4,
            _ => 5,
        },
    }
}

/// Rejections by stage, summed over objects, alone and with all five, per flavour (as a
/// share of the grasps tried).
fn print_reasons(tasks: &[Task], reasons: &[[[usize; STAGES.len()]; 3]]) {
    println!("\nWhere the rejected grasps failed (share of the rejections):\n");
    println!("| objects | flavour | {} |", STAGES.join(" | "));
    println!("|---|---|{}", "---|".repeat(STAGES.len()));
    for level in [1, 5] {
        for (f, name) in FLAVOURS.iter().enumerate() {
            let mut sum = [0usize; STAGES.len()];
            for (t, r) in tasks.iter().zip(reasons) {
                if t.level == level {
                    for (k, v) in r[f].iter().enumerate() {
                        sum[k] += v;
                    }
                }
            }
            let total: usize = tasks.iter().filter(|t| t.level == level).count();
            let all: f64 = sum.iter().sum::<usize>().max(1) as f64;
            let cells: Vec<String> = sum
                .iter()
                .map(|v| format!("{:.1} %", 100.0 * *v as f64 / all))
                .collect();
            println!("| {level} ({total}) | {name} | {} |", cells.join(" | "));
        }
    }
}

fn print_tables(objects: &[StudyObject], tasks: &[Task], counts: &[[usize; 3]], n: usize) {
    println!("Table II: feasible grasps per object (of {n} per flavour), mean ± std\n");
    println!("| objects on the table | scenes × objects | pinch | envelope | mixed |");
    println!("|---|---|---|---|---|");
    for level in 1..=5 {
        let rows: Vec<&[usize; 3]> = tasks
            .iter()
            .zip(counts)
            .filter(|(t, _)| t.level == level)
            .map(|(_, c)| c)
            .collect();
        let cell = |f: usize| {
            let v: Vec<f64> = rows.iter().map(|c| c[f] as f64).collect();
            let (m, s) = mean_std(&v);
            format!("{m:.1} ± {s:.1}")
        };
        println!(
            "| {level} | {} | {} | {} | {} |",
            rows.len(),
            cell(0),
            cell(1),
            cell(2)
        );
    }
    println!("\nPer object, alone (3 placements) and with all five (mean ± std):\n");
    println!("| object | pinch alone | envelope alone | pinch, 5 objects | envelope, 5 objects |");
    println!("|---|---|---|---|---|");
    for (o, obj) in objects.iter().enumerate() {
        let at = |level: usize, f: usize| {
            let v: Vec<f64> = tasks
                .iter()
                .zip(counts)
                .filter(|(t, _)| t.level == level && t.object == o)
                .map(|(_, c)| c[f] as f64)
                .collect();
            let (m, s) = mean_std(&v);
            format!("{m:.1} ± {s:.1}")
        };
        println!(
            "| {} | {} | {} | {} | {} |",
            obj.name,
            at(1, 0),
            at(1, 1),
            at(5, 0),
            at(5, 1)
        );
    }
}

/// First feasible (mixed grasps, one random target per scene): the online decision time.
fn first_feasible_times(
    objects: &[StudyObject],
    grasps: &[Vec<Vec<GraspRecord>>],
    scenes: &[Vec<(usize, PoseJson)>],
    velvet: &Gripper,
) {
    let first = selector(velvet, "first_feasible");
    let mut times = Vec::new();
    let mut found = 0;
    for (k, placed) in scenes.iter().enumerate() {
        let sc = scene(objects, placed);
        let (object, pose) = placed[k % placed.len()];
        let X_BO = graspkit_spatial::Pose::try_from(pose).expect("a pose");
        let t = Instant::now();
        let sel = first.select(&Request {
            grasps: &grasps[object][2],
            X_BO,
            reference: None,
            scene: &sc,
            target: sc.index_of(objects[object].name),
            top: 1,
        });
        times.push(t.elapsed().as_secs_f64() * 1e3);
        found += usize::from(sel.best().is_some());
    }
    times.sort_by(f64::total_cmp);
    let at = |p: f64| times[((times.len() - 1) as f64 * p) as usize];
    println!(
        "\nFirst feasible with the motion plan (mixed grasps, {} cluttered scenes, one target each): a grasp in {found}; median {:.1} ms, p90 {:.1} ms, max {:.1} ms",
        times.len(),
        at(0.5),
        at(0.9),
        at(1.0)
    );
}

/// Fig. 8: per object, the feasible grasps of each flavour over the scenes whose object
/// count `level` accepts, as boxplots (box: quartiles, line: median, whiskers: min and max).
fn fig8(
    objects: &[StudyObject],
    tasks: &[Task],
    counts: &[[usize; 3]],
    title: &str,
    level: impl Fn(usize) -> bool,
) -> String {
    let (w, h, left, bottom, top) = (960.0, 420.0, 60.0, 360.0, 40.0);
    let colours = ["#3b7dd8", "#d8653b", "#5aa05a"];
    let group = (w - left - 20.0) / objects.len() as f64;
    let mut values: Vec<Vec<Vec<f64>>> = vec![vec![Vec::new(); 3]; objects.len()];
    for (t, c) in tasks.iter().zip(counts) {
        if level(t.level) {
            for f in 0..3 {
                values[t.object][f].push(c[f] as f64);
            }
        }
    }
    let highest = values
        .iter()
        .flatten()
        .flatten()
        .fold(1.0f64, |a, &b| a.max(b));
    // Five gridlines at round numbers.
    let max = (highest / 5.0 / 5.0).ceil().max(1.0) * 5.0 * 5.0;
    let y = |v: f64| bottom - (bottom - top) * v / max;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    s += &format!(
        "<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{title}</text>\n",
        w / 2.0
    );
    for k in 0..=5 {
        let v = max * k as f64 / 5.0;
        s += &format!(
            "<line x1=\"{left}\" x2=\"{}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{v:.0}</text>\n",
            w - 20.0,
            y(v),
            y(v),
            left - 6.0,
            y(v) + 4.0
        );
    }
    s += &format!(
        "<text transform=\"translate(16 {:.1}) rotate(-90)\" text-anchor=\"middle\">feasible grasps</text>\n",
        (top + bottom) / 2.0
    );
    for (o, obj) in objects.iter().enumerate() {
        let x0 = left + group * o as f64;
        s += &format!(
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
            x0 + group / 2.0,
            bottom + 20.0,
            obj.name
        );
        for f in 0..3 {
            let mut v = values[o][f].clone();
            if v.is_empty() {
                continue;
            }
            v.sort_by(f64::total_cmp);
            let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
            let cx = x0 + group * (0.25 + 0.25 * f as f64);
            let bw = group * 0.18;
            s += &format!(
                "<line x1=\"{cx:.1}\" x2=\"{cx:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\"/>\n",
                y(q(0.0)),
                y(q(1.0))
            );
            s += &format!(
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{bw:.1}\" height=\"{:.1}\" fill=\"{}\" stroke=\"black\"/>\n",
                cx - bw / 2.0,
                y(q(0.75)),
                (y(q(0.25)) - y(q(0.75))).max(1.0),
                colours[f]
            );
            s += &format!(
                "<line x1=\"{:.1}\" x2=\"{:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\" stroke-width=\"2\"/>\n",
                cx - bw / 2.0,
                cx + bw / 2.0,
                y(q(0.5)),
                y(q(0.5))
            );
        }
    }
    for (f, name) in FLAVOURS.iter().enumerate() {
        let x = left + 10.0 + 120.0 * f as f64;
        s += &format!(
            "<rect x=\"{x}\" y=\"{}\" width=\"14\" height=\"14\" fill=\"{}\"/><text x=\"{}\" y=\"{}\">{name}</text>\n",
            bottom + 34.0,
            colours[f],
            x + 20.0,
            bottom + 46.0
        );
    }
    s += "</svg>\n";
    s
}
