//! Grasp-to-grasp planning on random pairs within one mode (issue 15's planning figure):
//! `cargo run --release -p graspkit-inhand --example plan_pairs [PAIRS [EXECUTE]]`, the
//! first EXECUTE solved plans per object also run in physics (20 g, μ 0.5, 20 N). Each
//! pair's start is a sampled grasp, its goal the next sampled grasp in the start's mode;
//! a third sample, when in another mode, times the planner's refusal.
use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::plan::{InHandSpace, PlanSettings, plan};
use graspkit_spatial::Vec3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn main() {
    let pairs: u64 = std::env::args()
        .nth(1)
        .map_or(100, |s| s.parse().expect("PAIRS"));
    let execute: usize = std::env::args()
        .nth(2)
        .map_or(0, |s| s.parse().expect("EXECUTE"));
    let settings = graspkit_simulation::SimSettings {
        mu: 0.5,
        ..Default::default()
    };
    let mut executed: Vec<(String, f64, bool)> = Vec::new();
    let g = builtin("bop").expect("bop");
    let objects = [
        ("cube 50 mm", shapes::cuboid(Vec3::splat(0.05))),
        ("cylinder 50 x 50 mm", shapes::cylinder(0.025, 0.05, 48)),
        ("sphere 50 mm", shapes::sphere(0.025, 48, 24)),
        (
            "bottle",
            shapes::bottle(shapes::BottleSize::default(), 48, 8),
        ),
    ];
    println!(
        "| object | pairs | trees met | solved | median s | p90 s | median steps | median error mm | cross-mode pairs refused | slowest refusal ms |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (name, mesh) in objects {
        let mut space = InHandSpace::new(&mesh, &g, PlanSettings::default()).expect("space");
        let (mut times, mut steps, mut errors, mut solved, mut met) =
            (Vec::new(), Vec::new(), Vec::new(), 0, 0);
        let (mut cross, mut refused, mut slowest) = (0, 0, 0.0f64);
        for k in 0..pairs {
            let mut rng = ChaCha8Rng::seed_from_u64(1000 + k);
            let draw = |rng: &mut ChaCha8Rng| (0..10_000).find_map(|_| space.sample_grasp(rng));
            let Some(a) = draw(&mut rng) else {
                println!("| {name} | no valid grasp in 10,000 samples |");
                break;
            };
            let mode = space.mode_of(&a);
            let Some(b) = (0..10_000).find_map(|_| {
                space
                    .sample_grasp(&mut rng)
                    .filter(|b| space.mode_of(b) == mode)
            }) else {
                println!("| {name} | no second grasp in the start's mode in 10,000 samples |");
                break;
            };
            if let Some(c) = draw(&mut rng).filter(|c| space.mode_of(c) != mode) {
                cross += 1;
                let p = plan(&mut space, &a, &c, k).expect("valid");
                refused += usize::from(p.unreachable);
                slowest = slowest.max(p.seconds);
            }
            let p = plan(&mut space, &a, &b, k).expect("valid");
            times.push(p.seconds);
            met += usize::from(p.connected);
            if p.solved && executed.iter().filter(|e| e.0 == name).count() < execute {
                let body = graspkit_simulation::SimObject::new(&mesh, Some(0.02), 1000.0, 400)
                    .expect("body");
                let e = graspkit_inhand::execute::execute(
                    &g,
                    &body,
                    &space.object,
                    &p,
                    10.0,
                    &settings,
                );
                executed.push((name.to_string(), e.error, e.held));
            }
            if p.solved {
                solved += 1;
                steps.push(p.steps.len() as f64);
                errors.push(p.error * 1e3);
            }
        }
        let med = |v: &mut Vec<f64>, q: f64| {
            v.sort_by(f64::total_cmp);
            v.get(((v.len() as f64 - 1.0) * q).round() as usize)
                .copied()
                .unwrap_or(f64::NAN)
        };
        println!(
            "| {name} | {pairs} | {met} | {solved} | {:.3} | {:.3} | {:.0} | {:.1} | {refused} of {cross} | {:.3} |",
            med(&mut times, 0.5),
            med(&mut times, 0.9),
            med(&mut steps, 0.5),
            med(&mut errors, 0.5),
            slowest * 1e3
        );
    }
    if execute > 0 {
        println!("\n| object | executed | within 10 mm of the goal | held | errors mm |");
        println!("|---|---|---|---|---|");
        let mut names: Vec<&String> = executed.iter().map(|e| &e.0).collect();
        names.dedup();
        for n in names {
            let e: Vec<_> = executed.iter().filter(|e| &e.0 == n).collect();
            let within = e.iter().filter(|e| e.1 < 0.01).count();
            let held = e.iter().filter(|e| e.2).count();
            let errs: Vec<String> = e.iter().map(|e| format!("{:.0}", e.1 * 1e3)).collect();
            println!(
                "| {n} | {} | {within} | {held} | {} |",
                e.len(),
                errs.join(" ")
            );
        }
    }
}
