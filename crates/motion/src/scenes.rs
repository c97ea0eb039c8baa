//! Tabletop scenes for benchmarks, studies and tests: a table whose top is the plane z = 0
//! of B (the arm stands on it at the origin) and objects standing on it in front of the
//! arm. Seeded: the same seed gives the same scene.

use crate::world::{Obstacle, box_obstacle, cylinder_obstacle};
use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The table: 1.6 × 1.6 m, 5 cm thick, top at z = 0, centred 0.3 m in front of the arm.
pub fn table() -> Obstacle {
    box_obstacle(
        "table",
        Pose::from_translation(Vec3::new(0.3, 0.0, -0.025)),
        Vec3::new(1.6, 1.6, 0.05),
    )
}

/// The table and `n` objects (boxes and cylinders, 4–10 cm across, 5–20 cm tall) at
/// random places 0.35–0.7 m in front of the arm, within ±0.3 m sideways, at random
/// yaws, at least 12 cm apart.
pub fn tabletop(n: usize, seed: u64) -> Vec<Obstacle> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = vec![table()];
    let mut centres: Vec<Vec3> = Vec::new();
    let mut tries = 0;
    while centres.len() < n && tries < 10_000 {
        tries += 1;
        let c = Vec3::new(
            rng.random_range(0.35..0.7),
            rng.random_range(-0.3..0.3),
            0.0,
        );
        if centres.iter().any(|p| (*p - c).length() < 0.12) {
            continue;
        }
        let height = rng.random_range(0.05..0.2);
        let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let X_BS = Pose::from_parts(
            c + Vec3::new(0.0, 0.0, height / 2.0),
            Rotation::from_axis_angle(Vec3::Z, yaw),
        );
        let name = format!("object{}", centres.len() + 1);
        out.push(if rng.random_bool(0.5) {
            box_obstacle(
                &name,
                X_BS,
                Vec3::new(
                    rng.random_range(0.04..0.1),
                    rng.random_range(0.04..0.1),
                    height,
                ),
            )
        } else {
            cylinder_obstacle(&name, X_BS, rng.random_range(0.02..0.05), height)
        });
        centres.push(c);
    }
    out
}
