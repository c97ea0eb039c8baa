//! In-hand planning's hot paths: `cargo bench -p graspkit-inhand --bench inhand`.
//!
//! - `model_step_*`: one quasi-static primitive step (rotate about the contacts, re-centre,
//!   check the grasp) on a 50 mm sphere's simplified hull (400 vertices) and a cube's (8);
//! - `plan_sphere`: one grasp-to-grasp plan on the sphere (a fixed pair);
//! - `modes_cylinder`: the grasp modes of a 50 × 50 mm cylinder from 200 sampled grasps,
//!   without the connection plans (`inhand modes --connect 0`), the space built each time;
//! - `primitive_sim_translate`: a 20 mm closed-loop translation in the physics simulator,
//!   the baseline the quasi-static model replaces inside the planner.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::control::{ControlSettings, LoopKind, hold};
use graspkit_inhand::modes::{ModeOptions, grasp_modes};
use graspkit_inhand::plan::{InHandSpace, PlanSettings, plan};
use graspkit_inhand::{PoseSensor, Primitive, run_primitive};
use graspkit_simulation::{SimObject, SimSettings, object};
use graspkit_spatial::{Pose, Vec3};
use rand::SeedableRng;

fn main() {
    divan::main();
}

fn space(mesh: &graspkit_geometry::Mesh) -> InHandSpace {
    InHandSpace::new(mesh, &builtin("bop").unwrap(), PlanSettings::default()).unwrap()
}

fn bench_step(b: divan::Bencher, mesh: graspkit_geometry::Mesh) {
    let s = space(&mesh);
    let start = s.object.settle(&Pose::IDENTITY).unwrap();
    // One 2 mm-equivalent pitch step (0.063 rad), the planner's validity check spacing.
    b.bench_local(|| {
        s.object
            .apply(divan::black_box(&start), Primitive::Pitch, 0.0628, 0.002)
    });
}

#[divan::bench]
fn model_step_sphere(b: divan::Bencher) {
    bench_step(b, shapes::sphere(0.025, 48, 24));
}

#[divan::bench]
fn model_step_cube(b: divan::Bencher) {
    bench_step(b, shapes::cuboid(Vec3::splat(0.05)));
}

#[divan::bench(sample_count = 10)]
fn plan_sphere(b: divan::Bencher) {
    let mesh = shapes::sphere(0.025, 48, 24);
    // The first sampled pair of the planning figure (seed 1000), solved.
    let s0 = space(&mesh);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1000);
    let mut draw = || (0..1000).find_map(|_| s0.sample_grasp(&mut rng)).unwrap();
    let (a, goal) = (draw(), draw());
    b.bench_local(|| {
        // A fresh space each time: the candidate cache starts empty, as for a new request.
        let mut s = space(&mesh);
        plan(&mut s, &a, &goal, 0).unwrap()
    });
}

#[divan::bench(sample_count = 20)]
fn modes_cylinder(b: divan::Bencher) {
    let mesh = shapes::cylinder(0.025, 0.05, 48);
    let options = ModeOptions {
        connect: 0,
        ..ModeOptions::default()
    };
    b.bench_local(|| grasp_modes(&mut space(&mesh), &options).modes.len());
}

#[divan::bench(sample_count = 5)]
fn primitive_sim_translate(b: divan::Bencher) {
    let g = builtin("bop").unwrap();
    let o = SimObject::new(
        &shapes::sphere(0.025, 48, 24),
        Some(0.05),
        1000.0,
        object::DEFAULT_HULL_DIRECTIONS,
    )
    .unwrap();
    let settings = SimSettings {
        mu: 0.5,
        ..SimSettings::default()
    };
    b.bench_local(|| {
        let mut run = hold(&g, &o, &Pose::IDENTITY, 10.0, true, &settings);
        run_primitive(
            &mut run,
            &g,
            Primitive::Translate,
            0.02,
            LoopKind::Closed,
            &ControlSettings::default(),
            &mut PoseSensor::exact(),
        )
    });
}
