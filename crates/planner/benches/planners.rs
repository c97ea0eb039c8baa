//! Grasp synthesis on the built-in 16,128-triangle bottle (70 mm across, 230 mm tall):
//! one restart of each planner, the contact energy, the relevance filter, and a whole
//! default plan on two threads.
//!
//! `cargo bench -p graspkit-planner --bench planners`

use graspkit_geometry::shapes;
use graspkit_gripper::{Gripper, builtin};
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::energy::{DEFAULT_DISTANCE_SCALE, contact_energy};
use graspkit_planner::normal_constrained::{NormalConstrained, NormalOptions, Optimizer};
use graspkit_planner::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::sync::LazyLock;

fn main() {
    divan::main();
}

static BOTTLE: LazyLock<PlanObject> =
    LazyLock::new(|| PlanObject::new("bottle", shapes::bottle(Default::default(), 128, 60)));

fn ctx<'a>(g: &'a Gripper, set: &str) -> PlanContext<'a> {
    PlanContext::new(
        &BOTTLE,
        g,
        BOTTLE.frame(0.5, 8),
        &ContactChoice::Set(set.into()),
    )
    .unwrap()
}

#[divan::bench(sample_count = 20)]
fn antipodal_restart_32_samples(bencher: divan::Bencher) {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let c = ctx(&g, "pinch");
    let p = Antipodal {
        options: AntipodalOptions::default(),
    };
    let mut r = 0;
    bencher.bench_local(|| {
        r += 1;
        p.restart(&c, 1, r).grasps.len()
    });
}

#[divan::bench(sample_count = 10)]
fn annealing_restart_4000_steps(bencher: divan::Bencher) {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let c = ctx(&g, "pinch");
    let p = Annealing {
        options: AnnealingOptions::default(),
    };
    let mut r = 0;
    bencher.bench_local(|| {
        r += 1;
        p.restart(&c, 1, r).grasps.len()
    });
}

/// One normal-constrained restart (4 rolls × 120 evaluations), with each minimiser.
#[divan::bench(sample_count = 10, args = [Optimizer::Annealing, Optimizer::NelderMead])]
fn normal_restart_velvet_envelope(bencher: divan::Bencher, optimizer: Optimizer) {
    let g = builtin::builtin("velvet").unwrap();
    let c = ctx(&g, "envelope");
    let p = NormalConstrained {
        options: NormalOptions {
            optimizer,
            ..NormalOptions::default()
        },
    };
    let mut r = 0;
    bencher.bench_local(|| {
        r += 1;
        p.restart(&c, 1, r).grasps.len()
    });
}

/// One energy evaluation: 30 virtual contacts of the jaw, 2 cm from the bottle's side.
#[divan::bench]
fn contact_energy_jaw_near_bottle(bencher: divan::Bencher) {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let contacts = g.contact_set("pinch").unwrap().contacts.clone();
    let q = g.posture(&[0.0]);
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.08),
        Rotation::from_axis_angle(Vec3::Y, std::f64::consts::FRAC_PI_2),
    );
    bencher.bench_local(|| {
        contact_energy(
            &g,
            &BOTTLE.query,
            divan::black_box(&X_OG),
            &q,
            &contacts,
            DEFAULT_DISTANCE_SCALE,
        )
    });
}

/// The whole default `graspkit plan --gripper robotiq-2f85` on two threads (antipodal,
/// 300 distinct grasps, volumes of the written ones included).
#[divan::bench(sample_count = 3)]
fn default_plan_robotiq_two_threads() -> usize {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let c = ctx(&g, "pinch");
    let p = Antipodal {
        options: AntipodalOptions::default(),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let report = pool.install(|| {
        plan(
            &p,
            &c,
            &Budget::new(128, Some(300)),
            1,
            &RelevanceOptions {
                half_turn_symmetric: true,
                ..Default::default()
            },
            &|_| {},
        )
    });
    report.grasps.len()
}

/// The relevance filter over 2000 grasps scattered in a 4 cm cube.
#[divan::bench]
fn relevance_filter_2000(bencher: divan::Bencher) {
    let mut grasps: Vec<Grasp> = (0..2000)
        .map(|i| {
            let t = i as f64;
            Grasp {
                X_OG: Pose::from_parts(
                    Vec3::new((t * 0.37).sin(), (t * 0.73).cos(), (t * 0.11).sin()) * 0.02,
                    Rotation::from_axis_angle(Vec3::new(1.0, t.sin(), t.cos()).normalize(), t),
                ),
                q: vec![],
                pregrasp_q: vec![],
                contacts: vec![],
                epsilon: (t * 0.13).sin().abs(),
                volume: None,
                energy: None,
                planner: "bench",
                seed: 0,
                restart: i,
            }
        })
        .collect();
    relevance::sort_best_first(&mut grasps, Rank::Epsilon);
    let options = RelevanceOptions::default();
    bencher.bench_local(|| relevance::relevant(&grasps, &options).len());
}
