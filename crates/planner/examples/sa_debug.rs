//! Quick look at SA on the built-in bottle: FC counts for one gripper and settings.
//! `cargo run --release -p graspkit-planner --example sa_debug -- GRIPPER S STEPS RESTARTS`
use graspkit_geometry::shapes;
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let g = graspkit_gripper::builtin::builtin(args.get(1).map_or("robotiq-2f85", |s| s)).unwrap();
    let s: f64 = args.get(2).map_or(0.005, |s| s.parse().unwrap());
    let steps: u64 = args.get(3).map_or(4000, |s| s.parse().unwrap());
    let restarts: u64 = args.get(4).map_or(8, |s| s.parse().unwrap());
    let mesh = shapes::bottle(Default::default(), 64, 16);
    let object = PlanObject::new("bottle", mesh);
    let frame = object.frame(0.5, 8);
    let ctx = PlanContext::new(
        &object,
        &g,
        frame,
        &ContactChoice::Set(g.contact_sets[0].name.clone()),
    )
    .unwrap();
    let sa = Annealing {
        options: AnnealingOptions {
            distance_scale: s,
            steps,
            ..Default::default()
        },
    };
    let t = std::time::Instant::now();
    let (mut closed, mut fc, mut contacts) = (0, 0, 0);
    for r in 0..restarts {
        let out = sa.restart(&ctx, 1, r);
        closed += out.grasps.len();
        fc += out.grasps.iter().filter(|g| g.force_closure()).count();
        contacts += out.grasps.iter().map(|g| g.contacts.len()).sum::<usize>();
    }
    println!(
        "s {s} steps {steps}: {closed} closed, {fc} FC, {:.1} contacts/grasp, {:.2} s",
        contacts as f64 / closed.max(1) as f64,
        t.elapsed().as_secs_f64()
    );
}
