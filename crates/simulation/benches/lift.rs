//! Lift tests per second: `cargo bench -p graspkit-simulation --bench lift`.
//!
//! The full protocol (close, settle 0.25 s, lift 10 cm in 1 s, shake 2 s, hold 0.5 s) of the
//! robotiq-2f85 on a 16,128-triangle sphere (r 35 mm, 0.2 kg) with its simplified hull,
//! against the same on an 8-vertex box as the baseline.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_simulation::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

fn main() {
    divan::main();
}

fn from_above() -> Pose {
    Pose::from_parts(
        Vec3::ZERO,
        Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI),
    )
}

/// Lift tests of the robotiq-2f85 holding the 16,128-triangle sphere with `settings`.
fn bench_sphere(b: divan::Bencher, settings: SimSettings) {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::sphere(0.035, 128, 64);
    assert_eq!(m.triangles().len(), 16_128);
    let o = SimObject::new(&m, Some(0.2), 1000.0, object::DEFAULT_HULL_DIRECTIONS).unwrap();
    let q = g.open_posture();
    let options = LiftOptions {
        settings,
        ..LiftOptions::default()
    };
    let r = lift_test(&g, &o, &from_above(), &q, &options);
    assert!(r.success, "{r:?}");
    b.bench_local(|| lift_test(&g, &o, &from_above(), &q, &options));
}

#[divan::bench(sample_count = 10)]
fn lift_sphere_16k(b: divan::Bencher) {
    bench_sphere(b, SimSettings::default());
}

/// The same without the patch-torsion contact hook (its cost's baseline).
#[divan::bench(sample_count = 10)]
fn lift_sphere_16k_no_patch_torsion(b: divan::Bencher) {
    let settings = SimSettings {
        patch_torsion: false,
        ..SimSettings::default()
    };
    bench_sphere(b, settings);
}

/// The same with the settings before 2026-12-17 (1/240 s, 8 substeps, no back-drive
/// damping): the baseline of the finer step's cost.
#[divan::bench(sample_count = 10)]
fn lift_sphere_16k_240hz(b: divan::Bencher) {
    let settings = SimSettings {
        dt: 1.0 / 240.0,
        solver_iterations: 8,
        jaw_damping: 0.0,
        ..SimSettings::default()
    };
    bench_sphere(b, settings);
}

#[divan::bench(sample_count = 10)]
fn lift_box(b: divan::Bencher) {
    let g = builtin("robotiq-2f85").unwrap();
    let m = shapes::cuboid(Vec3::new(0.04, 0.05, 0.04));
    let o = SimObject::new(&m, Some(0.2), 1000.0, 64).unwrap();
    let q = g.open_posture();
    b.bench_local(|| lift_test(&g, &o, &from_above(), &q, &LiftOptions::default()));
}
