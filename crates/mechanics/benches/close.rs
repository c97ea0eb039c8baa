//! Closing the parallel jaw and extracting its contacts, and gripper-vs-object collision
//! checks, on a 16k-triangle object.
//!
//! `cargo bench -p graspkit-mechanics --bench close`

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};

fn main() {
    divan::main();
}

/// A 16,128-triangle sphere of radius 30 mm and 64 grasps from above with G's position
/// jittered by up to ±8 mm and its yaw spread over a half turn.
fn setup() -> (Gripper, MeshQuery, Vec<Pose>) {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let mesh = shapes::sphere(0.03, 128, 64);
    let object = MeshQuery::new(&mesh, &validate(&mesh));
    let poses = (0..64)
        .map(|i| {
            let t = i as f64 / 64.0;
            let yaw = Rotation::from_axis_angle(Vec3::Z, std::f64::consts::PI * t);
            let down = Rotation::from_axis_angle(Vec3::X, std::f64::consts::PI);
            let offset = Vec3::new(
                0.008 * (7.0 * t).sin(),
                0.008 * (5.0 * t).cos(),
                0.008 * (3.0 * t).sin(),
            );
            Pose::from_parts(offset, yaw * down)
        })
        .collect();
    (g, object, poses)
}

#[divan::bench]
fn close_and_extract_contacts(bencher: divan::Bencher) {
    let (g, object, poses) = setup();
    let q0 = g.posture(&[f64::INFINITY]);
    let options = ContactOptions::default();
    bencher
        .counter(divan::counter::ItemsCount::new(poses.len()))
        .bench(|| {
            poses
                .iter()
                .map(|X_OG| {
                    let c = close::close(&g, X_OG, &q0, &object);
                    contacts::extract_contacts(
                        &g,
                        X_OG,
                        &c.q,
                        &c.touching,
                        &c.touches,
                        &object,
                        &options,
                    )
                    .len()
                })
                .sum::<usize>()
        });
}

#[divan::bench]
fn collision_check(bencher: divan::Bencher) {
    let (g, object, poses) = setup();
    let q0 = g.posture(&[f64::INFINITY]);
    bencher
        .counter(divan::counter::ItemsCount::new(poses.len()))
        .bench(|| {
            poses
                .iter()
                .map(|X_OG| collision::colliding_links(&g, X_OG, &q0, &object).len())
                .sum::<usize>()
        });
}

#[divan::bench]
fn evaluate_with_epsilon(bencher: divan::Bencher) {
    let (g, object, poses) = setup();
    let q0 = g.posture(&[f64::INFINITY]);
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.03,
            mu: 0.5,
            edges: 8,
        },
    };
    bencher
        .counter(divan::counter::ItemsCount::new(poses.len()))
        .bench(|| {
            poses
                .iter()
                .map(|X_OG| {
                    evaluate_grasp(&g, &object, &frame, X_OG, &q0, true)
                        .quality
                        .epsilon
                })
                .sum::<f64>()
        });
}

/// The three-finger hand (revolute joints: stepping and bisection, breakaway, self-collision)
/// closing on the same sphere from above, with the same jitter.
#[divan::bench]
fn close_barrett(bencher: divan::Bencher) {
    let (_, object, poses) = setup();
    let g = builtin::builtin("barrett").unwrap();
    let q0 = g.posture(&[f64::NEG_INFINITY, 0.0]);
    let poses: Vec<Pose> = poses
        .iter()
        .map(|X_OG| {
            let mut p = *X_OG;
            p.translation.z -= 0.005; // palm clear of the 30 mm sphere
            p
        })
        .collect();
    bencher
        .counter(divan::counter::ItemsCount::new(poses.len()))
        .bench(|| {
            poses
                .iter()
                .map(|X_OG| close::close(&g, X_OG, &q0, &object).touching.len())
                .sum::<usize>()
        });
}
