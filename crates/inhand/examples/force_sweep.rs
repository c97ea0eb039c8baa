//! The thesis's force and torque characterisation (§3.3.1, Fig. 3-8) in simulation:
//! `cargo run --release -p graspkit-inhand --example force_sweep [MU]`.

use graspkit_gripper::builtin::builtin;
use graspkit_inhand::Primitive;
use graspkit_inhand::limits::{clamped_reading, linear_fit, test_object, thesis_at_40n};
use graspkit_simulation::{SimObject, SimSettings, object};

fn main() {
    let mu: f64 = std::env::args()
        .nth(1)
        .map_or(0.46, |s| s.parse().expect("MU"));
    let g = builtin("bop").expect("bop");
    let settings = SimSettings {
        mu,
        ..SimSettings::default()
    };
    println!(
        "| primitive | object | 10 N | 20 N | 30 N | 40 N | slope per N | R² | thesis at 40 N |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for p in Primitive::ALL {
        let (mesh, X_OG) = test_object(p);
        let o = SimObject::new(&mesh, Some(0.1), 1000.0, object::DEFAULT_HULL_DIRECTIONS)
            .expect("object");
        let readings: Vec<_> = [10.0, 20.0, 30.0, 40.0]
            .iter()
            .map(|&f| clamped_reading(&g, &o, &X_OG, p, f, &settings))
            .collect();
        let (slope, _, r2) = linear_fit(&readings);
        let cells: Vec<String> = readings.iter().map(|r| format!("{:.3}", r.value)).collect();
        let what = if p == Primitive::Roll {
            "19.05 mm cylinder"
        } else {
            "6.35 mm plate"
        };
        println!(
            "| {} | {what} | {} | {slope:.4} | {r2:.4} | {} |",
            p.as_str(),
            cells.join(" | "),
            thesis_at_40n(p)
        );
    }
}
