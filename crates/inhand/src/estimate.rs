//! The change of the held object's grasp `X_GO` since a primitive began, estimated as the
//! thesis's controllers do (§3.1.3, Fig. 3-3), and a pose sensor standing in for motion
//! capture.
//!
//! - Pitch: a ray fixed to the object that starts along y of G (the closing axis, which
//!   a roll leaves in place), projected onto G's yz plane; the angle it has turned about
//!   x, tracked through full turns.
//! - Roll: a ray that starts along x of G (which a pitch leaves in place), projected onto
//!   G's xz plane; the angle about y, tracked alike.
//! - z: the displacement along z of G of the object point that began at G's origin, i.e.
//!   the translation of `X_GO · X_GO0⁻¹`, so a rotation about G's origin adds none.
//!
//! The thesis's approximation holds while the other rotation stays small; it projects
//! one ray along x for both angles, we take for each angle the ray the other primitive
//! does not move.

use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::collections::VecDeque;
use std::f64::consts::{PI, TAU};

/// The estimated change since the start: `z` metres, `pitch` and `roll` radians.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Change {
    pub z: f64,
    pub pitch: f64,
    pub roll: f64,
}

/// An angle tracked through full turns from successive wrapped readings.
#[derive(Clone, Copy, Debug)]
struct Unwrapped {
    last: f64,
    total: f64,
}

impl Unwrapped {
    fn new(reading: f64) -> Unwrapped {
        Unwrapped {
            last: reading,
            total: 0.0,
        }
    }

    fn update(&mut self, reading: f64) -> f64 {
        let mut d = reading - self.last;
        d -= TAU * (d / TAU).round();
        self.last = reading;
        self.total += d;
        self.total
    }
}

/// Estimates [`Change`] from successive `X_GO` readings.
#[derive(Clone, Debug)]
pub struct Estimator {
    X_GO0: Pose,
    /// The rays in O.
    pitch_ray_O: Vec3,
    roll_ray_O: Vec3,
    pitch: Unwrapped,
    roll: Unwrapped,
}

/// The angle about x of a ray's projection on the yz plane (0 along +y).
fn pitch_angle(r: Vec3) -> f64 {
    r.z.atan2(r.y)
}

/// The angle about y of a ray's projection on the xz plane (0 along +x).
fn roll_angle(r: Vec3) -> f64 {
    (-r.z).atan2(r.x)
}

impl Estimator {
    /// Starts at the grasp `X_GO0`.
    pub fn new(X_GO0: Pose) -> Estimator {
        let R_OG = X_GO0.rotation.inverse();
        Estimator {
            X_GO0,
            pitch_ray_O: R_OG * Vec3::Y,
            roll_ray_O: R_OG * Vec3::X,
            pitch: Unwrapped::new(0.0),
            roll: Unwrapped::new(0.0),
        }
    }

    /// The grasp it started from.
    pub fn start(&self) -> Pose {
        self.X_GO0
    }

    /// The change at the grasp `X_GO`; call at least every half turn of either angle.
    pub fn update(&mut self, X_GO: &Pose) -> Change {
        let pitch = self
            .pitch
            .update(pitch_angle(X_GO.rotation * self.pitch_ray_O));
        let roll = self
            .roll
            .update(roll_angle(X_GO.rotation * self.roll_ray_O));
        let moved = *X_GO * self.X_GO0.inverse();
        Change {
            z: moved.translation.z,
            pitch,
            roll,
        }
    }
}

/// A pose sensor: the true `X_GO` with Gaussian noise (position σ metres, rotation σ
/// radians about a random axis) delivered `latency` readings late. Seeded: the same seed
/// gives the same readings.
#[derive(Clone, Debug)]
pub struct PoseSensor {
    pub sigma_position: f64,
    pub sigma_angle: f64,
    pub latency: usize,
    rng: ChaCha8Rng,
    queue: VecDeque<Pose>,
}

impl PoseSensor {
    /// A perfect sensor (no noise, no latency).
    pub fn exact() -> PoseSensor {
        PoseSensor::new(0.0, 0.0, 0, 0)
    }

    pub fn new(sigma_position: f64, sigma_angle: f64, latency: usize, seed: u64) -> PoseSensor {
        PoseSensor {
            sigma_position,
            sigma_angle,
            latency,
            rng: ChaCha8Rng::seed_from_u64(seed),
            queue: VecDeque::new(),
        }
    }

    /// One standard normal sample (Box–Muller; two uniform draws per sample keep the
    /// sequence simple to reproduce).
    fn normal(&mut self) -> f64 {
        let u: f64 = 1.0 - self.rng.random::<f64>();
        let v: f64 = self.rng.random::<f64>();
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }

    fn gaussian_vec(&mut self) -> Vec3 {
        Vec3::new(self.normal(), self.normal(), self.normal())
    }

    /// Feeds the true pose and returns the reading the controller sees now.
    pub fn read(&mut self, X_GO: &Pose) -> Pose {
        let dp = self.gaussian_vec() * self.sigma_position;
        let axis = self.gaussian_vec().normalize_or(Vec3::X);
        let angle = (self.normal() * self.sigma_angle).clamp(-PI, PI);
        let noisy = Pose::from_parts(
            X_GO.translation + dp,
            Rotation::from_axis_angle(axis, angle) * X_GO.rotation,
        );
        self.queue.push_back(noisy);
        while self.queue.len() > self.latency + 1 {
            self.queue.pop_front();
        }
        self.queue[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn about(axis: Vec3, a: f64) -> Pose {
        Pose::from_rotation(Rotation::from_axis_angle(axis, a))
    }

    #[test]
    fn rotations_about_g_are_tracked_through_full_turns() {
        // An object grasped off its own axes, turned about x of G by 5 turns in 0.1-turn steps.
        let X_GO0 = Pose::from_parts(
            Vec3::new(0.0, 0.01, 0.02),
            Rotation::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.7),
        );
        let mut e = Estimator::new(X_GO0);
        let mut c = Change::default();
        for k in 1..=100 {
            c = e.update(&(about(Vec3::X, 0.05 * TAU * k as f64) * X_GO0));
        }
        assert!((c.pitch - 10.0 * PI).abs() < 1e-9, "{c:?}");
        assert!(c.roll.abs() < 1e-9 && c.z.abs() < 1e-12, "{c:?}");
        let mut e = Estimator::new(X_GO0);
        for k in 1..=30 {
            c = e.update(&(about(Vec3::Y, -0.1 * k as f64) * X_GO0));
        }
        assert!((c.roll + 3.0).abs() < 1e-9 && c.pitch.abs() < 1e-9, "{c:?}");
    }

    #[test]
    fn z_change_excludes_the_rotation() {
        let X_GO0 = Pose::from_translation(Vec3::new(0.0, 0.0, 0.015));
        let mut e = Estimator::new(X_GO0);
        let moved = Pose::from_translation(Vec3::new(0.0, 0.0, 0.02)) * about(Vec3::X, 0.3) * X_GO0;
        let c = e.update(&moved);
        assert!(
            (c.z - 0.02).abs() < 1e-12 && (c.pitch - 0.3).abs() < 1e-12,
            "{c:?}"
        );
    }

    #[test]
    fn the_sensor_is_late_and_noisy_as_told_and_repeatable() {
        let poses: Vec<Pose> = (0..5)
            .map(|k| Pose::from_translation(Vec3::new(0.0, 0.0, k as f64)))
            .collect();
        let mut s = PoseSensor::new(0.0, 0.0, 2, 1);
        let read: Vec<f64> = poses.iter().map(|p| s.read(p).translation.z).collect();
        assert_eq!(read, vec![0.0, 0.0, 0.0, 1.0, 2.0]);
        let noisy = |seed| {
            let mut s = PoseSensor::new(1e-3, 0.01, 0, seed);
            (0..200)
                .map(|_| s.read(&Pose::IDENTITY))
                .collect::<Vec<_>>()
        };
        assert_eq!(noisy(7), noisy(7));
        let sd = (noisy(7)
            .iter()
            .map(|p| p.translation.x.powi(2))
            .sum::<f64>()
            / 200.0)
            .sqrt();
        assert!((sd - 1e-3).abs() < 2.5e-4, "σ {sd}");
    }
}
