//! Modular designs for built-in objects: `cargo run --release -p graspkit-design --example design_report`.

use graspkit_design::*;
use graspkit_geometry::shapes;
use graspkit_planner::PlanObject;
use graspkit_spatial::Vec3;

fn main() {
    let objects = [
        ("sphere r 40 mm", shapes::sphere(0.04, 48, 24)),
        (
            "box 60 × 50 × 80 mm",
            shapes::cuboid(Vec3::new(0.06, 0.05, 0.08)),
        ),
        (
            "bottle 70 × 230 mm",
            shapes::bottle(Default::default(), 64, 16),
        ),
        ("sphere r 150 mm", shapes::sphere(0.15, 48, 24)),
    ];
    println!("| object | M_min | M_max | M | configurations tried | found | epsilon | seconds |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, mesh) in objects {
        let o = [PlanObject::new(name, mesh)];
        let t = std::time::Instant::now();
        let r = design(&o, &DesignOptions::default());
        let (found, eps) = match &r.found {
            Some(f) => (
                format!(
                    "{} {:?}",
                    f.configuration.base.as_str(),
                    f.configuration.fingers
                ),
                format!("{:.3}", f.epsilon),
            ),
            None => ("none".into(), "-".into()),
        };
        println!(
            "| {name} | {} | {} | {} | {} | {found} | {eps} | {:.2} |",
            r.modules_per_finger_min,
            r.modules_per_finger_max,
            r.modules_per_finger,
            r.trials.len(),
            t.elapsed().as_secs_f64()
        );
    }
}
