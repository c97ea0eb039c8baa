//! Numerical inverse kinematics within joint limits: damped least squares whose damping
//! falls with the error (so it ends as Gauss–Newton and converges quadratically), with
//! seeded random restarts. Hand-written: the few Rust IK crates either lack joint limits
//! and restarts or pull in a whole robotics framework; this is 80 lines on nalgebra.

use crate::chain::SerialChain;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Settings; the defaults reach 1e-9 m and 1e-8 rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Iterations per attempt.
    pub iterations: usize,
    /// Attempts (the first from `seed_q` if given, the rest from random configurations).
    pub attempts: usize,
    /// Converged when the position error (metres) and rotation error (radians) are below.
    pub position_tolerance: f64,
    pub rotation_tolerance: f64,
    /// Keep this far inside every joint limit (radians or metres).
    pub margin: f64,
    /// Seed of the random restarts.
    pub seed: u64,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            iterations: 100,
            attempts: 30,
            position_tolerance: 1e-9,
            rotation_tolerance: 1e-8,
            margin: 0.0,
            seed: 0,
        }
    }
}

/// A solution: joint values and the remaining errors.
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution {
    pub q: Vec<f64>,
    /// Metres.
    pub position_error: f64,
    /// Radians.
    pub rotation_error: f64,
    /// Attempts used (1 = the first converged).
    pub attempts: usize,
}

/// The rotation vector (axis × angle, radians) of a unit quaternion, the shorter way
/// round; accurate for tiny angles too (2 atan2(|v|, w), not 2 acos(w)).
pub fn rotation_vector(q: graspkit_spatial::Quat) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let v = Vec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s < 1e-300 {
        return Vec3::ZERO;
    }
    v * (2.0 * s.atan2(q.w) / s)
}

/// Position (metres) and rotation (radians) between two poses.
pub fn pose_distance(a: &Pose, b: &Pose) -> (f64, f64) {
    (
        (a.translation - b.translation).length(),
        rotation_vector(a.rotation * b.rotation.inverse()).length(),
    )
}

/// The 6-vector error from `X` to `target`: position difference and rotation vector, in B.
fn error(X: &Pose, target: &Pose) -> (Vec3, Vec3) {
    (
        target.translation - X.translation,
        rotation_vector(target.rotation * X.rotation.inverse()),
    )
}

/// Joint values putting the chain's tip at `X_BT` (tip frame in the base frame), within
/// limits minus `margin`; None if no attempt converged.
pub fn solve(
    chain: &SerialChain,
    X_BT: &Pose,
    seed_q: Option<&[f64]>,
    options: &IkOptions,
) -> Option<IkSolution> {
    let n = chain.dof();
    let (lo, hi): (Vec<f64>, Vec<f64>) = chain
        .joints
        .iter()
        .map(|j| (j.lower + options.margin, j.upper - options.margin))
        .unzip();
    if lo.iter().zip(&hi).any(|(l, h)| l > h) {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    for attempt in 0..options.attempts.max(1) {
        let mut q: Vec<f64> = match (attempt, seed_q) {
            (0, Some(s)) if s.len() == n => s.to_vec(),
            _ => (0..n).map(|k| rng.random_range(lo[k]..=hi[k])).collect(),
        };
        for k in 0..n {
            q[k] = q[k].clamp(lo[k], hi[k]);
        }
        for _ in 0..options.iterations {
            let (X, J) = chain.fk_and_jacobian(&q);
            let (dp, dr) = error(&X, X_BT);
            let (ep, er) = (dp.length(), dr.length());
            if ep < options.position_tolerance && er < options.rotation_tolerance {
                return Some(IkSolution {
                    q,
                    position_error: ep,
                    rotation_error: er,
                    attempts: attempt + 1,
                });
            }
            let e = nalgebra::DVector::from_column_slice(&[dp.x, dp.y, dp.z, dr.x, dr.y, dr.z]);
            // Damping falls with the error: robust far away, Gauss–Newton close in.
            let lambda = (ep + 0.1 * er).min(0.05);
            let jjt = &J * J.transpose() + nalgebra::DMatrix::identity(6, 6) * (lambda * lambda);
            let Some(y) = jjt.lu().solve(&e) else {
                break;
            };
            let step = J.transpose() * y;
            for k in 0..n {
                q[k] = (q[k] + step[k]).clamp(lo[k], hi[k]);
            }
        }
    }
    None
}
