//! Reproduces the synthesis figures of docs/benchmarks.md on built-in objects:
//! `cargo run --release -p graspkit-planner --example synthesis_report`
//!
//! Objects: the built-in bottle at 16,128 triangles (70 mm across, 230 mm tall), a 35 mm
//! sphere, a 60 × 50 × 80 mm box and a cup (80 mm across, 100 mm tall, 5 mm wall). Each
//! line is one plan with the CLI's defaults unless it says otherwise.

use graspkit_geometry::{Mesh, shapes};
use graspkit_gripper::{Gripper, builtin};
use graspkit_mechanics::collision::in_collision;
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::normal_constrained::{NormalConstrained, NormalOptions};
use graspkit_planner::*;
use graspkit_spatial::Vec3;
use std::collections::{BTreeMap, BTreeSet};

fn budget(restarts: u64, grasps: Option<usize>, keep_all: bool) -> Budget {
    Budget {
        restarts,
        grasps,
        time_limit: None,
        keep_without_force_closure: keep_all,
        min_epsilon: 0.0,
        rank: Rank::Epsilon,
    }
}

fn run(
    planner: &dyn Planner,
    object: &PlanObject,
    g: &Gripper,
    set: &str,
    budget: Budget,
    threads: usize,
) -> PlanReport {
    let ctx = PlanContext::new(
        object,
        g,
        object.frame(0.5, 8),
        &ContactChoice::Set(set.into()),
    )
    .unwrap();
    // The plan runs on the caller's pool: one of `threads` threads.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        plan(
            planner,
            &ctx,
            &budget,
            1,
            &RelevanceOptions {
                half_turn_symmetric: g.max_jaw_opening().is_some(),
                ..Default::default()
            },
            &|_| {},
        )
    })
}

fn line(what: &str, r: &PlanReport) {
    println!(
        "| {what} | {:.2} | {} | {} | {} | {} | {:.4} |",
        r.elapsed.as_secs_f64(),
        r.restarts,
        r.candidates,
        r.force_closure,
        r.relevant,
        r.grasps.first().map_or(0.0, |g| g.epsilon)
    );
}

fn main() {
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    println!("threads: {threads}\n");
    println!("| plan | seconds | restarts | candidates | force closure | distinct | best ε |");
    println!("|---|---|---|---|---|---|---|");
    let bottle = PlanObject::new("bottle", shapes::bottle(Default::default(), 128, 60));
    let jaw = builtin::builtin("robotiq-2f85").unwrap();
    let default_plan = jaw_rows(&bottle, &jaw, threads);
    barrett_rows(threads);
    velvet_table(threads);
    soundness(&default_plan, &jaw, &bottle);
    determinism(&bottle, &jaw, threads);
}

/// The bottle with the jaw: antipodal and SA under several budgets; returns the default
/// plan.
fn jaw_rows(bottle: &PlanObject, jaw: &Gripper, threads: usize) -> PlanReport {
    let sa = Annealing {
        options: AnnealingOptions::default(),
    };
    let antipodal = Antipodal {
        options: AntipodalOptions::default(),
    };
    let r = run(
        &antipodal,
        bottle,
        jaw,
        "pinch",
        budget(128, Some(300), false),
        threads,
    );
    line("bottle, robotiq-2f85, antipodal (default)", &r);
    let default_plan = r;
    let r = run(
        &antipodal,
        bottle,
        jaw,
        "pinch",
        budget(128, None, false),
        threads,
    );
    line("bottle, robotiq-2f85, antipodal, whole budget", &r);
    let r = run(
        &sa,
        bottle,
        jaw,
        "pinch",
        budget(64, Some(300), false),
        threads,
    );
    line("bottle, robotiq-2f85, sa (4000 steps)", &r);
    for (steps, restarts) in [(70_000u64, 8u64), (16_000, 32), (2_000, 128)] {
        let p = Annealing {
            options: AnnealingOptions {
                steps,
                ..Default::default()
            },
        };
        let r = run(
            &p,
            bottle,
            jaw,
            "pinch",
            budget(restarts, None, false),
            threads,
        );
        line(
            &format!("bottle, robotiq-2f85, sa {restarts} × {steps} steps"),
            &r,
        );
    }
    let graspit = Annealing {
        options: AnnealingOptions::graspit(),
    };
    let r = run(
        &graspit,
        bottle,
        jaw,
        "pinch",
        budget(4, None, false),
        threads,
    );
    line("bottle, robotiq-2f85, sa GraspIt! defaults, 4 restarts", &r);

    default_plan
}

/// SA with the Barrett hand on a sphere, a box and a cup.
fn barrett_rows(threads: usize) {
    let sa = Annealing {
        options: AnnealingOptions::default(),
    };
    let objects: Vec<(&str, Mesh)> = vec![
        ("sphere", shapes::sphere(0.035, 64, 32)),
        ("box", shapes::cuboid(Vec3::new(0.06, 0.05, 0.08))),
        ("cup", shapes::cup(0.04, 0.1, 0.005, 64)),
    ];
    let barrett = builtin::builtin("barrett").unwrap();
    for (name, mesh) in &objects {
        let o = PlanObject::new(name, mesh.clone());
        let r = run(
            &sa,
            &o,
            &barrett,
            "pinch",
            budget(64, Some(300), false),
            threads,
        );
        line(&format!("{name}, barrett, sa"), &r);
    }
}

/// The Velvet with the normal-constrained planner: feasible grasps and the links they touch.
fn velvet_table(threads: usize) {
    println!(
        "\nVelvet, normal-constrained planner, 256 surface vertices (or samples) per object:\n"
    );
    println!(
        "| object | contacts | feasible (E ≤ 20) | force closure | links touching (share of grasps) |"
    );
    println!("|---|---|---|---|---|");
    let velvet = builtin::builtin("velvet").unwrap();
    let normal = NormalConstrained {
        options: NormalOptions::default(),
    };
    let velvet_objects = [
        ("sphere", shapes::sphere(0.035, 64, 32)),
        ("box", shapes::cuboid(Vec3::new(0.06, 0.05, 0.08))),
        ("bottle", shapes::bottle(Default::default(), 128, 60)),
    ];
    for (name, mesh) in &velvet_objects {
        let o = PlanObject::new(name, mesh.clone());
        for set in ["pinch", "envelope"] {
            let r = run(&normal, &o, &velvet, set, budget(256, None, true), threads);
            let mut links: BTreeMap<String, usize> = BTreeMap::new();
            for g in &r.grasps {
                // Link families: left and right phalanges count as one.
                let touched: BTreeSet<String> = g
                    .contacts
                    .iter()
                    .map(|c| {
                        let name = &velvet.links()[c.link].name;
                        name.replace("left_", "").replace("right_", "")
                    })
                    .collect();
                for l in touched {
                    *links.entry(l).or_default() += 1;
                }
            }
            let n = r.grasps.len().max(1);
            let families: Vec<String> = links
                .iter()
                .map(|(l, k)| format!("{l} {:.0}%", 100.0 * *k as f64 / n as f64))
                .collect();
            println!(
                "| {name} | {set} | {} | {} | {} |",
                r.candidates,
                r.force_closure,
                families.join(", ")
            );
        }
    }
}

/// Soundness of the default plan's top 10, analytically: both pads touch, the open gripper
/// at X_OG does not penetrate, force closure at 0.5.
fn soundness(default_plan: &PlanReport, jaw: &Gripper, bottle: &PlanObject) {
    let mut sound = 0;
    for g in default_plan.grasps.iter().take(10) {
        let pads: BTreeSet<usize> = g.contacts.iter().map(|c| c.link).collect();
        let open_free = !in_collision(jaw, &g.X_OG, &g.pregrasp_q, &bottle.query);
        if pads.len() == 2 && open_free && g.epsilon > 0.0 {
            sound += 1;
        }
    }
    println!("\nTop 10 of the default bottle plan analytically sound: {sound}/10");
}

/// Determinism: one thread against all of them.
fn determinism(bottle: &PlanObject, jaw: &Gripper, threads: usize) {
    let antipodal = Antipodal {
        options: AntipodalOptions::default(),
    };
    let one = run(
        &antipodal,
        bottle,
        jaw,
        "pinch",
        budget(32, Some(50), false),
        1,
    );
    let all = run(
        &antipodal,
        bottle,
        jaw,
        "pinch",
        budget(32, Some(50), false),
        threads,
    );
    println!(
        "Same grasps with 1 and {threads} threads: {}",
        one.grasps == all.grasps
    );
}
