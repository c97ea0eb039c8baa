//! RRT-Connect for the Panda among a table and five objects: `queries` random queries whose
//! start and goal are collision-free, each planned with its own seed; prints the solved
//! fraction, time percentiles per solved query and whether every path re-checks free at
//! 1 mm / 0.01 rad.
//!
//! With `near` as the third argument the goals are pre-grasp-like: the hand 5–30 cm over
//! the table among the objects (0.3–0.8 m in front, within ±0.4 m sideways).
//!
//! `cargo run --release -p graspkit-motion --example rrt_study [queries] [scene seed] [near]`

use graspkit_motion::{
    ArmModel, PlanSettings, Scratch, SweepBound, World, plan_path, scenes, verify,
};
use rand::{Rng, SeedableRng};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let queries: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1000);
    let scene_seed: u64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1);
    let near = args.get(3).is_some_and(|a| a == "near");
    let gripper = graspkit_gripper::builtin::builtin("panda-hand").expect("built in");
    let model = ArmModel::panda()
        .with_gripper(
            &gripper,
            &graspkit_spatial::Pose::IDENTITY,
            &gripper.open_posture(),
        )
        .expect("the open posture");
    let world = World::new(model, scenes::tabletop(5, scene_seed));
    let bound = SweepBound::new(&world.model);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut scratch = Scratch::default();
    let mut free = |goal: bool| loop {
        let q: Vec<f64> = world
            .model
            .chain
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        if goal && near {
            let p = world.model.chain.fk(&q).translation;
            if !(p.z > 0.05 && p.z < 0.3 && p.x > 0.3 && p.x < 0.8 && p.y.abs() < 0.4) {
                continue;
            }
        }
        if !world.collides(&q, &mut scratch) {
            return q;
        }
    };
    let (mut times, mut failed, mut unverified, mut straight) = (Vec::new(), 0, 0, 0);
    let mut checks = 0u64;
    let mut tree_times = Vec::new();
    for i in 0..queries {
        let (a, b) = (free(false), free(true));
        let settings = PlanSettings {
            seed: i as u64,
            step: std::env::var("STEP")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(PlanSettings::default().step),
            shortcut_tries: std::env::var("SHORTCUTS")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(PlanSettings::default().shortcut_tries),
            ..PlanSettings::default()
        };
        let began = Instant::now();
        match plan_path(&world, &bound, &a, &b, &settings) {
            Ok(p) => {
                times.push(began.elapsed().as_secs_f64());
                checks += p.checks;
                straight += usize::from(p.iterations == 0);
                if p.iterations > 0 {
                    tree_times.push(began.elapsed().as_secs_f64());
                }
                if verify(&world, &p.waypoints).is_some() {
                    unverified += 1;
                }
            }
            Err(e) => {
                failed += 1;
                eprintln!("query {i}: {e}");
            }
        }
    }
    times.sort_by(f64::total_cmp);
    tree_times.sort_by(f64::total_cmp);
    let at = |v: &[f64], p: f64| {
        v.get(((v.len() as f64 - 1.0) * p) as usize)
            .map_or(f64::NAN, |t| t * 1e3)
    };
    let pct = |p: f64| at(&times, p);
    println!(
        "{queries} queries, {} solved ({:.1} %, {straight} by the straight segment), {failed} failed, {unverified} paths not free at 1 mm / 0.01 rad",
        times.len(),
        100.0 * times.len() as f64 / queries as f64
    );
    println!(
        "per solved query: median {:.2} ms, p90 {:.2} ms, p99 {:.2} ms, max {:.2} ms; {:.0} collision checks per query",
        pct(0.5),
        pct(0.9),
        pct(0.99),
        pct(1.0),
        checks as f64 / times.len().max(1) as f64
    );
    println!(
        "queries that needed the trees ({}): median {:.2} ms, p90 {:.2} ms, max {:.2} ms",
        tree_times.len(),
        at(&tree_times, 0.5),
        at(&tree_times, 0.9),
        at(&tree_times, 1.0)
    );
}
