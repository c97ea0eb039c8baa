//! The grasp-type experiment of the FROG thesis (§4.1.3, §4.2.2) on the simulated hand:
//! hard grasps of training and test objects from above at four depths, each labelled by
//! the links that touch (all or all but one finger alike: proximal, distal or both), the
//! largest finger stiffness δf/δe of each close, a k-nearest-neighbours classifier (k = 5,
//! on the stiffness's logarithm) fitted on the training objects and scored on the others,
//! its confusion table and the stiffnesses per class as an SVG strip plot.
//!
//! `cargo run --release -p graspkit --example frog_stiffness [-- OUT.svg]`
//!
//! An experiment, not a use case: it measures whether the simulated stiffness carries the
//! grasp type (docs/frog.md reports what it found).

use graspkit::frog::plot::{Axes, Series, Style, write_line_svg};
use graspkit::frog::{FrogGraspRequest, GraspType, grasp};
use graspkit_geometry::{Mesh, shapes, write_mesh};
use rayon::prelude::*;
use std::collections::BTreeMap;

/// An object: name, mesh, half its height along z (m).
fn objects(training: bool) -> Vec<(String, Mesh, f64)> {
    let sphere = |d: f64| {
        (
            format!("sphere {d:.0}"),
            shapes::sphere(d / 2e3, 32, 16),
            d / 2e3,
        )
    };
    let puck = |d: f64, h: f64| {
        (
            format!("puck {d:.0}x{h:.0}"),
            shapes::cylinder(d / 2e3, h / 1e3, 64),
            h / 2e3,
        )
    };
    let cuboid = |x: f64, y: f64, z: f64| {
        (
            format!("box {x:.0}x{y:.0}x{z:.0}"),
            shapes::cuboid(graspkit_spatial::Vec3::new(x, y, z) / 1e3),
            z / 2e3,
        )
    };
    let capsule = |r: f64, l: f64| {
        (
            format!("capsule {r:.0}/{l:.0}"),
            shapes::capsule(r / 1e3, l / 1e3, 32, 8),
            (l / 2.0 + r) / 1e3,
        )
    };
    let prism = |side: f64, h: f64| {
        (
            format!("prism {side:.0}x{h:.0}"),
            shapes::cylinder(side / 1e3 / 3f64.sqrt(), h / 1e3, 3),
            h / 2e3,
        )
    };
    if training {
        vec![
            sphere(40.0),
            sphere(60.0),
            sphere(100.0),
            puck(100.0, 20.0),
            puck(120.0, 40.0),
            cuboid(50.0, 50.0, 50.0),
            cuboid(80.0, 80.0, 40.0),
            capsule(25.0, 60.0),
        ]
    } else {
        vec![
            sphere(50.0),
            sphere(70.0),
            sphere(80.0),
            sphere(90.0),
            sphere(110.0),
            sphere(120.0),
            puck(80.0, 20.0),
            puck(90.0, 40.0),
            puck(110.0, 30.0),
            puck(120.0, 20.0),
            cuboid(60.0, 60.0, 60.0),
            cuboid(100.0, 60.0, 30.0),
            cuboid(70.0, 70.0, 70.0),
            cuboid(90.0, 90.0, 30.0),
            cuboid(110.0, 70.0, 20.0),
            cuboid(40.0, 40.0, 80.0),
            capsule(20.0, 40.0),
            capsule(30.0, 50.0),
            prism(60.0, 50.0),
            prism(90.0, 50.0),
            puck(70.0, 60.0),
        ]
    }
}

/// The palm's gaps above the object's top, m.
const GAPS: [f64; 4] = [0.003, 0.015, 0.03, 0.05];

/// One labelled close: object, gap, grasp type, largest finger stiffness (N/m).
type Sample = (String, f64, GraspType, f64);

fn collect(training: bool, dir: &std::path::Path) -> Vec<Sample> {
    let jobs: Vec<(String, std::path::PathBuf, f64, f64)> = objects(training)
        .into_iter()
        .enumerate()
        .flat_map(|(i, (name, mesh, half))| {
            let path = dir.join(format!("{}{i}.stl", if training { "a" } else { "b" }));
            write_mesh(&mesh, &path).unwrap();
            GAPS.map(|gap| (name.clone(), path.clone(), half, gap))
        })
        .collect();
    jobs.par_iter()
        .filter_map(|(name, path, half, gap)| {
            let mut req = FrogGraspRequest::new(path);
            req.depth = Some(half + gap);
            // A start that overlaps the object is refused (a wide box at the palm).
            let r = grasp(&req).ok()?;
            // The thesis's assumption: every finger touches the same way (one odd finger
            // allowed here, as one cable closes all).
            let agree = r.fingers.iter().filter(|f| f.kind == r.grasp_type).count();
            (r.grasp_type != GraspType::None && agree >= 4)
                .then(|| (name.clone(), *gap, r.grasp_type, r.max_finger_stiffness))
        })
        .collect()
}

/// The k-NN vote on ln(stiffness); ties go to the nearest neighbour's class.
fn classify(train: &[Sample], k: f64, neighbours: usize) -> GraspType {
    let mut by_distance: Vec<(f64, GraspType)> = train
        .iter()
        .map(|s| ((s.3.ln() - k.ln()).abs(), s.2))
        .collect();
    by_distance.sort_by(|a, b| a.0.total_cmp(&b.0));
    let near = &by_distance[..neighbours.min(by_distance.len())];
    let mut votes: BTreeMap<GraspType, usize> = BTreeMap::new();
    for (_, t) in near {
        *votes.entry(*t).or_default() += 1;
    }
    let best = votes.values().copied().max().unwrap_or(0);
    near.iter()
        .map(|n| n.1)
        .find(|t| votes[t] == best)
        .unwrap_or(GraspType::None)
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/frog-stiffness.svg".into());
    let dir = tempfile::tempdir().unwrap();
    let start = std::time::Instant::now();
    let train = collect(true, dir.path());
    let test = collect(false, dir.path());
    let classes = [GraspType::Proximal, GraspType::Distal, GraspType::Both];
    let mut confusion = [[0usize; 3]; 3];
    for s in &test {
        let truth = classes.iter().position(|&c| c == s.2).unwrap();
        let guess = classes
            .iter()
            .position(|&c| c == classify(&train, s.3, 5))
            .unwrap();
        confusion[truth][guess] += 1;
    }
    println!(
        "{} training and {} test grasps kept ({:.1} s)",
        train.len(),
        test.len(),
        start.elapsed().as_secs_f64()
    );
    println!("| true \\ classified | proximal | distal | both | recall |\n|---|---|---|---|---|");
    for (i, row) in confusion.iter().enumerate() {
        let n: usize = row.iter().sum();
        println!(
            "| {} | {} | {} | {} | {} |",
            classes[i],
            row[0],
            row[1],
            row[2],
            if n > 0 {
                format!("{:.0} %", 100.0 * row[i] as f64 / n as f64)
            } else {
                "—".into()
            }
        );
    }
    let right: usize = (0..3).map(|i| confusion[i][i]).sum();
    println!(
        "overall {right} of {} ({:.0} %)",
        test.len(),
        100.0 * right as f64 / test.len().max(1) as f64
    );
    for (set, samples) in [("training", &train), ("test", &test)] {
        for c in classes {
            let mut k: Vec<f64> = samples.iter().filter(|s| s.2 == c).map(|s| s.3).collect();
            k.sort_by(f64::total_cmp);
            if let (Some(lo), Some(hi)) = (k.first(), k.last()) {
                println!("{set} {c}: {} grasps, {lo:.0}..{hi:.0} N/m", k.len());
            }
        }
    }
    // A strip per class, training below and test above each class's line.
    let series: Vec<Series> = classes
        .iter()
        .enumerate()
        .flat_map(|(i, &c)| {
            [("training", &train, -0.15), ("test", &test, 0.15)].map(|(set, samples, dy)| Series {
                name: format!("{c} ({set})"),
                points: samples
                    .iter()
                    .filter(|s| s.2 == c)
                    .map(|s| (s.3.log10(), i as f64 + dy))
                    .collect(),
                style: Style::Points,
            })
        })
        .collect();
    let axes = Axes {
        title: "largest finger stiffness per grasp type (0 proximal, 1 distal, 2 both)",
        x: "log10 stiffness (N/m)",
        y: "grasp type",
    };
    write_line_svg(std::path::Path::new(&out), &axes, &series).unwrap();
    println!("plot: {out}");
}
