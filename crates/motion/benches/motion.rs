//! Full-arm collision checks and RRT-Connect queries for the Panda (with its hand) among a
//! table and five objects (`scenes::tabletop(5, 1)`).

use graspkit_motion::{ArmModel, PlanSettings, Scratch, SweepBound, World, plan_path, scenes};
use rand::{Rng, SeedableRng};

fn main() {
    divan::main();
}

fn world() -> World {
    let gripper = graspkit_gripper::builtin::builtin("panda-hand").expect("built in");
    let model = ArmModel::panda()
        .with_gripper(
            &gripper,
            &graspkit_spatial::Pose::IDENTITY,
            &gripper.open_posture(),
        )
        .expect("the open posture");
    World::new(model, scenes::tabletop(5, 1))
}

fn configurations(world: &World, n: usize, free_only: bool) -> Vec<Vec<f64>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut s = Scratch::default();
    let mut out = Vec::new();
    while out.len() < n {
        let q: Vec<f64> = world
            .model
            .chain
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        if !free_only || !world.collides(&q, &mut s) {
            out.push(q);
        }
    }
    out
}

/// Checks at 1,024 random configurations in turn (collision-free ones only with
/// `free_only`), with the bodies as `check` says.
fn bench_checks(bencher: divan::Bencher, free_only: bool, check: graspkit_motion::Check) {
    let world = world();
    let qs = configurations(&world, 1024, free_only);
    let mut s = Scratch::default();
    let mut i = 0;
    bencher.bench_local(|| {
        i = (i + 1) % qs.len();
        world
            .first_hit_with(divan::black_box(&qs[i]), &mut s, check)
            .is_some()
    });
}

/// One full-arm check (8 links, the hand, table and 5 objects) at random configurations,
/// colliding or not: the planner's inner loop.
#[divan::bench]
fn full_arm_check(bencher: divan::Bencher) {
    bench_checks(bencher, false, graspkit_motion::Check::Exact);
}

/// The same at collision-free configurations (every pair that the boxes let through is
/// tested: the slow case).
#[divan::bench]
fn full_arm_check_free(bencher: divan::Bencher) {
    bench_checks(bencher, true, graspkit_motion::Check::Exact);
}

/// The check planning's edges make: the bodies grown by 2.5 mm (rounded shapes).
#[divan::bench]
fn full_arm_check_padded(bencher: divan::Bencher) {
    bench_checks(bencher, false, graspkit_motion::Check::Padded);
}

/// One RRT-Connect query between random collision-free configurations (64 queries in
/// turn, each with its own seed), shortcutting included.
#[divan::bench(sample_count = 64, sample_size = 1)]
fn rrt_connect_query(bencher: divan::Bencher) {
    let world = world();
    let bound = SweepBound::new(&world.model);
    let qs = configurations(&world, 128, true);
    let mut i = 0;
    bencher.bench_local(|| {
        i = (i + 1) % 64;
        let settings = PlanSettings {
            seed: i as u64,
            ..PlanSettings::default()
        };
        plan_path(&world, &bound, &qs[2 * i], &qs[2 * i + 1], &settings).is_ok()
    });
}
