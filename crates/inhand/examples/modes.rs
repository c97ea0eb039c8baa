//! Grasp modes of the thesis's shapes (§3.2, Fig. 3-4 to 3-7; issue 15 item 6):
//! `cargo run --release -p graspkit-inhand --example modes [GRASPS]`.
use graspkit_geometry::{Mesh, parts::prism, shapes};
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::modes::{ModeOptions, grasp_modes};
use graspkit_inhand::plan::{InHandSpace, PlanSettings};
use graspkit_spatial::Vec3;

fn main() {
    let grasps: usize = std::env::args()
        .nth(1)
        .map_or(200, |s| s.parse().expect("GRASPS"));
    let g = builtin("bop").expect("bop");
    println!(
        "| object | hull patches | mesh surfaces | draws | valid grasps | modes | largest modes (share, mesh surfaces, plans solved/tried) | cross-mode refusal ms | s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (name, mesh) in objects() {
        let mut space = InHandSpace::new(&mesh, &g, PlanSettings::default()).expect("space");
        let r = grasp_modes(
            &mut space,
            &ModeOptions {
                grasps,
                ..Default::default()
            },
        );
        let top: Vec<String> = r
            .modes
            .iter()
            .take(6)
            .map(|m| {
                format!(
                    "{} {:.0}% {} {}/{}",
                    m.label,
                    100.0 * m.share,
                    m.surfaces,
                    m.plans_solved,
                    m.plans_tried
                )
            })
            .collect();
        println!(
            "| {name} | {} | {} | {} | {} | {} | {} | {} | {:.1} |",
            r.patches,
            r.surfaces,
            r.draws,
            r.grasps,
            r.modes.len(),
            top.join(", "),
            r.cross_mode.map_or("-".into(), |c| format!(
                "{:.2}{}",
                c.seconds * 1e3,
                if c.refused { "" } else { " (searched)" }
            )),
            r.seconds
        );
    }
}

fn objects() -> Vec<(&'static str, Mesh)> {
    vec![
        ("cube 50 mm", shapes::cuboid(Vec3::splat(0.05))),
        ("cylinder 50 x 50 mm", shapes::cylinder(0.025, 0.05, 48)),
        ("sphere 50 mm", shapes::sphere(0.025, 48, 24)),
        ("square pyramid 50 mm", pyramid()),
        ("T-shape", t_shape()),
        ("cylinder with indentation", indented()),
        ("cylinder, rounded rims", rounded()),
    ]
}

fn pyramid() -> Mesh {
    shapes::revolve(
        "pyramid",
        &[(0.0, 0.0), (0.05 / 2f64.sqrt(), 0.0), (0.0, 0.05)],
        4,
    )
}

fn t_shape() -> Mesh {
    let p = |x: f64, y: f64| [x, y];
    let outline = [
        p(-0.01, 0.0),
        p(0.01, 0.0),
        p(0.01, 0.04),
        p(0.03, 0.04),
        p(0.03, 0.06),
        p(-0.03, 0.06),
        p(-0.03, 0.04),
        p(-0.01, 0.04),
    ];
    prism("T-shape", &outline, &[], 0.02).expect("T")
}

fn indented() -> Mesh {
    shapes::grooved_cylinder(0.025, 0.08, 0.035, 0.045, 0.004, 48)
}

fn rounded() -> Mesh {
    shapes::rounded_cylinder(0.025, 0.05, 0.008, 4, 48)
}
