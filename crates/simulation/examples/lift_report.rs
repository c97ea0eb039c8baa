//! Lift verdicts on a mixed set of grasps: planner output plus deliberately bad ones, on
//! several objects: `cargo run --release -p graspkit-simulation --example lift_report`.
//!
//! Per object: 30 antipodal grasps of the robotiq-2f85, and four perturbations of the
//! first three of them: off-centre (3 cm along the pads, away from the centre of mass),
//! edge (3 cm back along the approach, so only the pad tips reach the object), miss (10 cm
//! sideways) and deep (3 cm further in, the palm inside the object).

use graspkit_geometry::shapes::{self, BottleSize};
use graspkit_gripper::Gripper;
use graspkit_gripper::builtin::builtin;
use graspkit_planner::antipodal::Antipodal;
use graspkit_planner::{
    Budget, ContactChoice, PlanContext, PlanObject, PlanReport, RelevanceOptions, plan,
};
use graspkit_simulation::*;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use std::collections::BTreeMap;

fn main() {
    let g = builtin("robotiq-2f85").unwrap();
    let ketchup = BottleSize {
        body_radius: 0.03,
        body_height: 0.13,
        shoulder_height: 0.03,
        neck_radius: 0.012,
        neck_height: 0.04,
    };
    let objects = [
        (
            "ketchup bottle 60 × 200 mm, 0.3 kg",
            shapes::bottle(ketchup, 64, 16),
            0.3,
        ),
        (
            "box 60 × 50 × 120 mm, 0.3 kg",
            shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)),
            0.3,
        ),
        (
            "can r 33 × 120 mm, 0.35 kg",
            shapes::cylinder(0.033, 0.12, 64),
            0.35,
        ),
        (
            "sphere r 35 mm (16,128 triangles), 0.2 kg",
            shapes::sphere(0.035, 128, 64),
            0.2,
        ),
        (
            "mug without handle r 40 × 100 mm, 0.25 kg",
            shapes::cup(0.04, 0.1, 0.005, 64),
            0.25,
        ),
    ];
    // `--no-patch-torsion`: rapier's own twist friction, for an A/B of the correction.
    let patch_torsion = !std::env::args().any(|a| a == "--no-patch-torsion");
    let options = LiftOptions {
        settings: SimSettings {
            patch_torsion,
            contact_recycling: std::env::args().any(|a| a == "--recycling"),
            ..SimSettings::default()
        },
        ..LiftOptions::default()
    };
    for (name, mesh, mass) in objects {
        let po = PlanObject::new(name, mesh.clone());
        let (report, set) = grasp_set(&g, &po);
        let sim =
            SimObject::new(&mesh, Some(mass), 1000.0, object::DEFAULT_HULL_DIRECTIONS).unwrap();
        let starts: Vec<(Pose, Vec<f64>)> =
            set.iter().map(|(_, X)| (*X, g.open_posture())).collect();
        let t = std::time::Instant::now();
        let outcomes = lift_tests(&g, &sim, &starts, &options);
        let secs = t.elapsed().as_secs_f64();
        println!(
            "\n### {name}: {} grasps, {:.2} s on 2 threads\n",
            set.len(),
            secs
        );
        kinds_table(&set, &outcomes);
        by_verdict(&set, &outcomes, &report, po.center_of_mass);
        failures(&set, &outcomes);
    }
}

/// 30 planned grasps and, from the best three, grasps moved off-centre, to the edge, past
/// the object (a miss) and too deep.
fn grasp_set(g: &Gripper, po: &PlanObject) -> (PlanReport, Vec<(&'static str, Pose)>) {
    let ctx = PlanContext::new(po, g, po.frame(0.5, 8), &ContactChoice::All).unwrap();
    let budget = Budget::new(128, Some(30));
    let relevance = RelevanceOptions {
        distance: 0.01,
        angle: 20f64.to_radians(),
        half_turn_symmetric: true,
    };
    let planner = Antipodal {
        options: Default::default(),
    };
    let report = plan(&planner, &ctx, &budget, 1, &relevance, &|_| {});
    let mut set: Vec<(&str, Pose)> = report.grasps.iter().map(|x| ("planned", x.X_OG)).collect();
    let com = po.center_of_mass;
    for x in report.grasps.iter().take(3) {
        let X = x.X_OG;
        // Along the pads (x of G), the side away from the centre of mass.
        let along = X.rotation * Vec3::X;
        let side = if (X.translation - com).dot(along) >= 0.0 {
            1.0
        } else {
            -1.0
        };
        let back = X.rotation * Vec3::Z;
        set.push((
            "off-centre",
            Pose::from_translation(along * 0.03 * side) * X,
        ));
        set.push(("edge", Pose::from_translation(-back * 0.03) * X));
        set.push(("miss", Pose::from_translation(along * 0.10 * side) * X));
        set.push(("deep", Pose::from_translation(back * 0.03) * X));
    }
    (report, set)
}

/// Verdicts by kind of grasp.
fn kinds_table(set: &[(&str, Pose)], outcomes: &[LiftOutcome]) {
    println!(
        "| kind | grasps | held | penetrates at start | closed on nothing | slipped | dropped | median slip of held, mm |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut kinds: BTreeMap<&str, Vec<&LiftOutcome>> = BTreeMap::new();
    for ((k, _), o) in set.iter().zip(outcomes) {
        kinds.entry(k).or_default().push(o);
    }
    for (k, os) in &kinds {
        let count = |f: &str| {
            os.iter()
                .filter(|o| o.failure.map(|x| x.as_str()) == Some(f))
                .count()
        };
        let mut slips: Vec<f64> = os
            .iter()
            .filter(|o| o.success)
            .map(|o| o.slip * 1e3)
            .collect();
        slips.sort_by(f64::total_cmp);
        let median = slips
            .get(slips.len() / 2)
            .map_or("-".into(), |s| format!("{s:.1}"));
        println!(
            "| {k} | {} | {} | {} | {} | {} | {} | {median} |",
            os.len(),
            os.iter().filter(|o| o.success).count(),
            count("penetrates at start"),
            count("closed on nothing"),
            count("slipped"),
            count("dropped"),
        );
    }
}

/// Planned grasps by verdict: the centre of mass's distance from the closing axis, the
/// planner's epsilon and the contact count.
fn by_verdict(set: &[(&str, Pose)], outcomes: &[LiftOutcome], report: &PlanReport, com: Vec3) {
    // Planned grasps: the centre of mass's distance from the closing axis (the line
    // through G along y of G), by verdict: the gravity and shake torques that turn the
    // object about the jaws grow with it.
    // ... and the planner's epsilon, and the contact count, by verdict.
    let mut by_verdict: BTreeMap<&str, Vec<(f64, f64, usize)>> = BTreeMap::new();
    for (((k, X), o), g) in set.iter().zip(outcomes).zip(&report.grasps) {
        if *k != "planned" {
            continue;
        }
        let axis = X.rotation * Vec3::Y;
        let r = com - X.translation;
        let offset = (r - axis * r.dot(axis)).length() * 1e3;
        by_verdict
            .entry(o.failure.map_or("held", |f| f.as_str()))
            .or_default()
            .push((offset, g.epsilon, g.contacts.len()));
    }
    for (v, d) in by_verdict {
        let median = |mut x: Vec<f64>| {
            x.sort_by(f64::total_cmp);
            x[x.len() / 2]
        };
        println!(
            "- planned, {v}: {} grasps; median centre-of-mass offset from the closing axis {:.1} mm, planner epsilon {:.3}, static contacts {:.0}",
            d.len(),
            median(d.iter().map(|e| e.0).collect()),
            median(d.iter().map(|e| e.1).collect()),
            median(d.iter().map(|e| e.2 as f64).collect()),
        );
    }
}

/// Each failure with its detail.
fn failures(set: &[(&str, Pose)], outcomes: &[LiftOutcome]) {
    for (i, ((k, _), o)) in set.iter().zip(outcomes).enumerate() {
        if let Some(f) = o.failure {
            let touch: Vec<&str> = o.contacts_closed.iter().map(|(n, _)| n.as_str()).collect();
            let detail = match f {
                Failure::PenetratesAtStart { depth } => {
                    format!("{:.1} mm overlap", depth * 1e3)
                }
                _ => format!(
                    "slip {:.1} mm, touched by [{}]",
                    o.slip * 1e3,
                    touch.join(", ")
                ),
            };
            println!("- grasp {i} ({k}): {}: {detail}", f.as_str());
        }
    }
}
