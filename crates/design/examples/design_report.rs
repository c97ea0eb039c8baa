//! Modular designs for built-in objects, single and as a set, with both planners:
//! `cargo run --release -p graspkit-design --example design_report`.

use graspkit_design::*;
use graspkit_geometry::shapes::{self, BottleSize};
use graspkit_planner::PlanObject;
use graspkit_spatial::Vec3;

fn ketchup() -> graspkit_geometry::Mesh {
    // 0.2 m tall, 0.06 m across (as `mesh make bottle` with these sizes).
    let size = BottleSize {
        body_radius: 0.03,
        body_height: 0.13,
        shoulder_height: 0.03,
        neck_radius: 0.012,
        neck_height: 0.04,
    };
    shapes::bottle(size, 64, 16)
}

fn main() {
    let cases: Vec<(&str, Vec<PlanObject>, DesignOptions)> = vec![
        (
            "sphere r 40 mm",
            vec![PlanObject::new("s", shapes::sphere(0.04, 48, 24))],
            DesignOptions::default(),
        ),
        (
            "box 60 × 50 × 80 mm",
            vec![PlanObject::new(
                "b",
                shapes::cuboid(Vec3::new(0.06, 0.05, 0.08)),
            )],
            DesignOptions::default(),
        ),
        (
            "ketchup bottle 60 × 200 mm",
            vec![PlanObject::new("k", ketchup())],
            DesignOptions::default(),
        ),
        (
            "ketchup bottle, SA planner (4 × 1500 steps)",
            vec![PlanObject::new("k", ketchup())],
            DesignOptions {
                planner: DesignPlanner::Annealing {
                    restarts: 4,
                    steps: 1500,
                },
                ..DesignOptions::default()
            },
        ),
        (
            "ketchup bottle, twists 0° and 90°",
            vec![PlanObject::new("k", ketchup())],
            DesignOptions {
                twists: vec![0.0, std::f64::consts::FRAC_PI_2],
                ..DesignOptions::default()
            },
        ),
        (
            "set: sphere r 40 mm + box + ketchup bottle",
            vec![
                PlanObject::new("s", shapes::sphere(0.04, 48, 24)),
                PlanObject::new("b", shapes::cuboid(Vec3::new(0.06, 0.05, 0.08))),
                PlanObject::new("k", ketchup()),
            ],
            DesignOptions::default(),
        ),
        (
            "sphere r 150 mm",
            vec![PlanObject::new("S", shapes::sphere(0.15, 48, 24))],
            DesignOptions::default(),
        ),
    ];
    println!(
        "| objects | M_min | M_max | M | configurations tried | found | Q | slowest configuration s | total s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, objects, options) in cases {
        let t = std::time::Instant::now();
        let r = design(&objects, &options);
        let (found, eps) = match &r.found {
            Some(f) => (
                format!(
                    "{} {:?}{}",
                    f.configuration.base.as_str(),
                    f.configuration.fingers,
                    if f.configuration.twisted() {
                        let degrees: Vec<Vec<f64>> = f
                            .configuration
                            .orientations
                            .iter()
                            .map(|o| o.iter().map(|v| v.to_degrees().round()).collect())
                            .collect();
                        format!(" module orientations {degrees:?}°")
                    } else {
                        String::new()
                    }
                ),
                format!("{:.3}", f.epsilon),
            ),
            None => ("none".into(), "-".into()),
        };
        let slowest = r.trials.iter().map(|t| t.seconds).fold(0.0, f64::max);
        println!(
            "| {name} | {} | {} | {} | {} | {found} | {eps} | {slowest:.3} | {:.2} |",
            r.modules_per_finger_min,
            r.modules_per_finger_max,
            r.modules_per_finger,
            r.trials.len(),
            t.elapsed().as_secs_f64()
        );
    }
}
