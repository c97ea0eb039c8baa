//! The use cases as a library caller (the Python bindings among them) calls them: the
//! baselines the bindings' overhead is measured against (crates/python/bench/overhead.py
//! builds the same inputs).
//!
//! `cargo bench -p graspkit --bench usecases`

use graspkit::grasp::evaluate_prepared;
use graspkit::mesh::{ShapeSpec, shape_mesh};
use graspkit::object::PlanObject;
use graspkit::quality::{ContactEntry, ContactsFile, contacts_quality_batch};
use graspkit::{Pose, Vec3, Xyz};

fn main() {
    divan::main();
}

/// Grasps of four contacts on a 0.05 m sphere, normals to its centre: contact k of grasp i
/// is point `i + k·B` of a golden-angle spiral of `4·B` points (so each grasp's contacts
/// are spread over the sphere). The bindings' benchmark builds the same grasps.
pub fn spiral_grasps(b: usize) -> Vec<ContactsFile> {
    let n = 4 * b;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let point = |j: usize| {
        let z = 1.0 - 2.0 * (j as f64 + 0.5) / n as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = j as f64 * golden;
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    };
    (0..b)
        .map(|i| ContactsFile {
            center_of_mass: Xyz {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
            torque_scale: 20.0,
            mu: None,
            edges: None,
            contacts: (0..4)
                .map(|k| {
                    let d = point(i + k * b);
                    ContactEntry {
                        point: (0.05 * d).into(),
                        normal: (-d).into(),
                    }
                })
                .collect(),
        })
        .collect()
}

/// 10,000 grasps, μ 0.5, 8 edges, on all cores (the global rayon pool): epsilon and the
/// wrench-space volume (a Qhull hull, most of the time) of each.
#[divan::bench(sample_count = 3)]
fn quality_batch_10000(bencher: divan::Bencher) {
    let grasps = spiral_grasps(10_000);
    bencher.bench(|| contacts_quality_batch(divan::black_box(&grasps), Some(0.5), Some(8)));
}

/// The ball and the Robotiq jaw with G at `height` above the ball's centre, approach
/// down, open.
fn ball_and_jaw(height: f64) -> (PlanObject, graspkit::Gripper, Pose, Vec<f64>) {
    let ball = shape_mesh(&ShapeSpec::Sphere {
        radius: 0.03,
        segments: 32,
        rings: 16,
    })
    .unwrap();
    let g = graspkit::gripper::builtin_gripper("robotiq-2f85").unwrap();
    // A half turn about x: G's approach (+z) points down -z of O.
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, height),
        graspkit_spatial::Quat::from_xyzw(1.0, 0.0, 0.0, 0.0),
    );
    let q = g.open_posture();
    (PlanObject::new("ball", ball), g, X_OG, q)
}

/// The Robotiq jaw closing on a 30 mm ball, G at its centre: two contacts (as
/// overhead.py's `evaluate` loop does).
#[divan::bench]
fn evaluate_prepared_ball(bencher: divan::Bencher) {
    let (object, g, X_OG, q) = ball_and_jaw(0.0);
    let r = evaluate_prepared(&object, &g, &X_OG, &q, true, (0.5, 8)).unwrap();
    assert_eq!(r.contacts.len(), 2);
    bencher.bench(|| evaluate_prepared(&object, &g, &X_OG, &q, true, (0.5, 8)).unwrap());
}

/// The jaw 0.5 m above the ball, closing on nothing: the call itself, nearly no work (the
/// baseline of the bindings' per-call overhead).
#[divan::bench]
fn evaluate_prepared_missed(bencher: divan::Bencher) {
    let (object, g, X_OG, q) = ball_and_jaw(0.5);
    let r = evaluate_prepared(&object, &g, &X_OG, &q, true, (0.5, 8)).unwrap();
    assert!(r.contacts.is_empty());
    bencher.bench(|| evaluate_prepared(&object, &g, &X_OG, &q, true, (0.5, 8)).unwrap());
}
