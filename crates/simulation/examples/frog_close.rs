//! A FROG close printed step by step (development aid): `cargo run --release -p
//! graspkit-simulation --example frog_close -- [diameter_m] [height_m] [limit_N]`.
use graspkit_geometry::shapes;
use graspkit_simulation::SimObject;
use graspkit_simulation::cable_close::{CableCloseOptions, TensionLimit, cable_close};
use graspkit_spatial::{Pose, Rotation, Vec3};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let d = args.first().copied().unwrap_or(0.07);
    let h = args.get(1).copied().unwrap_or(0.04);
    let limit = args.get(2).copied().unwrap_or(10.0);
    let g = graspkit_gripper::builtin::builtin("frog").unwrap();
    let mesh = shapes::sphere(d.max(0.01) / 2.0, 32, 16);
    let object = SimObject::new(&mesh, Some(0.1), 1000.0, 200).unwrap();
    // Palm above the sphere, fingers down; sphere centre `h` above the palm.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, h - g.X_EG().translation.z),
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    );
    let options = CableCloseOptions {
        duration: args.get(3).copied().unwrap_or(6.0),
        limit: TensionLimit::Constant(limit),
        with_object: d > 0.0,
        ..Default::default()
    };
    let mut options = options;
    if let Some(hz) = args.get(4) {
        options.settings = graspkit_simulation::SimSettings {
            dt: 1.0 / hz,
            ..Default::default()
        };
        options.sample_every = (options.sample_every as f64 * hz / 960.0).max(1.0) as usize;
    }
    options.gravity = std::env::var("NOGRAV").is_err();
    if let Ok(v) = std::env::var("CP") {
        options.settings.chain_pgs_iterations = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("CK") {
        options.cable_stiffness = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("CC") {
        options.cable_damping = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("FD") {
        options.flexure_damping = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("MB") {
        options.settings.multibody = v == "1";
    }
    if let Ok(v) = std::env::var("IT") {
        options.settings.solver_iterations = v.parse().unwrap();
    }
    if let Ok(d) = std::env::var("DENSITY") {
        options.settings.link_density = d.parse().unwrap();
    }
    let t = std::time::Instant::now();
    let out = cable_close(&g, &object, &X_OG, &options).unwrap();
    eprintln!("{} steps in {:.3} s", out.steps, t.elapsed().as_secs_f64());
    let zeros = out
        .samples
        .iter()
        .filter(|s| s.time > 0.5 && s.tension == 0.0)
        .count();
    eprintln!(
        "slack samples after 0.5 s: {zeros} of {}",
        out.samples.len()
    );
    if let Some(s) = out
        .samples
        .iter()
        .find(|s| s.time > 0.5 && s.tension == 0.0)
    {
        eprintln!("first slack at {:.3} s, p {:.4}", s.time, s.position);
    }
    for s in out.samples.iter().step_by(60) {
        println!(
            "{:.3} p {:.4} f {:.3} fh {:.3}",
            s.time, s.position, s.tension, s.hand_tension
        );
    }
    println!("contacts {:?}", out.contacts);
    let last = out.samples.last().unwrap();
    let tendon = g.tendon().unwrap();
    let arms = tendon.moment_arms(&g, &out.q);
    for (j, joint) in g.joints().iter().enumerate() {
        if let Some(sp) = joint.spring {
            println!(
                "{} spring {:.5} cable {:.5} arm {:.4}",
                joint.name,
                sp.stiffness * out.q[j],
                last.hand_tension * arms[j],
                arms[j]
            );
        }
    }
    let q: Vec<String> = out
        .q
        .iter()
        .map(|v| format!("{:.2}", v.to_degrees()))
        .collect();
    println!("q {}", q.join(" "));
}
