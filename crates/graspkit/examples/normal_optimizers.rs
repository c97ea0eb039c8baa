//! The Velvet planner's two minimisers compared on the clutter study's five objects: box-
//! constrained simulated annealing (the paper's, GraspIt!'s solver) and bounded Nelder–Mead,
//! each at a few energy-evaluation budgets per search, on the same surface vertices
//! (200 restarts × n_J = 4 searches per object and contact set), with Table I's bounds.
//! Feasible = a search's optimum with E ≤ E_max whose closing touches the object without
//! collision (ranked by energy, no force-closure filter, as the paper). Prints, per object,
//! set and minimiser, the distinct grasps found, the time, grasps per second and their
//! energies; then the totals.
//!
//! `cargo run --release -p graspkit --example normal_optimizers [--restarts N]`

mod common;

use graspkit::plan::plan_prepared;
use graspkit::plan_request::PlanRequest;
use graspkit::{GripperRef, Rank};
use graspkit_planner::PlanObject;
use graspkit_planner::normal_constrained::Optimizer;

/// (minimiser, evaluations per search): the default, and both at a larger budget.
const RUNS: [(Optimizer, usize); 4] = [
    (Optimizer::Annealing, 120),
    (Optimizer::NelderMead, 120),
    (Optimizer::Annealing, 400),
    (Optimizer::NelderMead, 400),
];

struct Row {
    grasps: usize,
    seconds: f64,
    energies: Vec<f64>,
    force_closure: usize,
}

fn run(object: &PlanObject, set: &str, optimizer: Optimizer, evals: usize, restarts: u64) -> Row {
    let mut req = PlanRequest::new(format!("{}.stl", object.name), GripperRef::named("velvet"));
    req.planner.contacts = Some(set.to_string());
    req.planner.normal.optimizer = optimizer;
    req.planner.normal.evaluations = evals;
    req.quality.rank = Rank::Energy;
    req.budget.grasps = 1_000_000;
    req.budget.max_restarts = Some(restarts);
    let out = plan_prepared(&req, object, &|_| {}).expect("planning");
    let mut energies: Vec<f64> = out.file.grasps.iter().filter_map(|g| g.energy).collect();
    energies.sort_by(f64::total_cmp);
    Row {
        grasps: out.file.grasps.len(),
        seconds: out.summary.seconds,
        energies,
        force_closure: out
            .file
            .grasps
            .iter()
            .filter(|g| g.quality.force_closure)
            .count(),
    }
}

fn median(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

fn name(o: Optimizer) -> &'static str {
    match o {
        Optimizer::Annealing => "annealing",
        Optimizer::NelderMead => "nelder-mead",
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let restarts = args
        .iter()
        .position(|a| a == "--restarts")
        .and_then(|i| args.get(i + 1)?.parse().ok())
        .unwrap_or(200u64);
    let threads = rayon::current_num_threads();
    println!("{restarts} restarts × 4 rolls per object and set; {threads} threads\n");
    println!(
        "| object | set | minimiser | evals | grasps | s | grasps/s | best E | median E | force closure |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut totals = vec![(0usize, 0.0f64, Vec::new()); RUNS.len()];
    for (name_o, mesh) in common::study_meshes() {
        let object = PlanObject::new(name_o, mesh);
        for set in ["pinch", "envelope"] {
            for (k, &(opt, evals)) in RUNS.iter().enumerate() {
                let r = run(&object, set, opt, evals, restarts);
                println!(
                    "| {name_o} | {set} | {} | {evals} | {} | {:.2} | {:.0} | {:.2} | {:.2} | {} |",
                    name(opt),
                    r.grasps,
                    r.seconds,
                    r.grasps as f64 / r.seconds,
                    r.energies.first().copied().unwrap_or(f64::NAN),
                    median(&r.energies),
                    r.force_closure
                );
                totals[k].0 += r.grasps;
                totals[k].1 += r.seconds;
                totals[k].2.extend(r.energies);
            }
        }
    }
    println!("\n| minimiser | evals | grasps | s | grasps/s | median E |");
    println!("|---|---|---|---|---|---|");
    for ((opt, evals), (n, s, mut e)) in RUNS.iter().zip(totals) {
        e.sort_by(f64::total_cmp);
        println!(
            "| {} | {evals} | {n} | {s:.2} | {:.0} | {:.2} |",
            name(*opt),
            n as f64 / s,
            median(&e)
        );
    }
}
