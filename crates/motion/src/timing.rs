//! Time parameterisation of a joint path: each straight segment gets the fastest
//! rest-to-rest trapezoidal (or triangular) speed profile that keeps every joint within its
//! velocity and acceleration limits, so the arm stops at every waypoint and follows the
//! collision-checked segments exactly. (Blending through waypoints would be faster but
//! leave the checked segments; shortcutting has already removed most waypoints.)

use serde::{Deserialize, Serialize};

/// Joint acceleration assumed when none is given (rad/s² or m/s²): below the rated
/// accelerations of the arms graspkit ships (the Panda's lowest is 7.5 rad/s²).
pub const DEFAULT_ACCELERATION: f64 = 5.0;

/// One timed waypoint: time from the start (seconds) and joint values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedPoint {
    pub t: f64,
    pub q: Vec<f64>,
}

/// A timed joint path: waypoints (the arm at rest at each), each segment a trapezoidal
/// profile with the segment's peak speed and acceleration in `segments`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedPath {
    pub points: Vec<TimedPoint>,
    /// Per segment: (peak path speed, path acceleration) in units of the segment per second
    /// (and per second²), so joint k's speed is `Δq_k ×` the path speed.
    pub segments: Vec<(f64, f64)>,
}

/// The fastest profile of a segment Δ: duration, peak speed and acceleration of s ∈ [0, 1].
fn profile(delta: &[f64], velocity: &[f64], acceleration: &[f64]) -> (f64, f64, f64) {
    let mut v = f64::INFINITY;
    let mut a = f64::INFINITY;
    for ((d, vk), ak) in delta.iter().zip(velocity).zip(acceleration) {
        let d = d.abs();
        if d > 0.0 {
            v = v.min(vk / d);
            a = a.min(ak / d);
        }
    }
    if !v.is_finite() {
        return (0.0, 0.0, 0.0);
    }
    if v * v / a >= 1.0 {
        // Triangular: accelerate half way, then brake.
        let t_half = (1.0 / a).sqrt();
        (2.0 * t_half, a * t_half, a)
    } else {
        (1.0 / v + v / a, v, a)
    }
}

/// Times `path` within per-joint `velocity` and `acceleration` limits (positive).
pub fn time_path(path: &[Vec<f64>], velocity: &[f64], acceleration: &[f64]) -> TimedPath {
    let mut points = Vec::with_capacity(path.len());
    let mut segments = Vec::new();
    let mut t = 0.0;
    if let Some(first) = path.first() {
        points.push(TimedPoint {
            t,
            q: first.clone(),
        });
    }
    for w in path.windows(2) {
        let delta: Vec<f64> = w[0].iter().zip(&w[1]).map(|(a, b)| b - a).collect();
        let (duration, v, a) = profile(&delta, velocity, acceleration);
        t += duration;
        segments.push((v, a));
        points.push(TimedPoint { t, q: w[1].clone() });
    }
    TimedPath { points, segments }
}

impl TimedPath {
    /// Total duration, seconds.
    pub fn duration(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.t)
    }

    /// Joint values at time `t` (clamped to the path's span).
    pub fn sample(&self, t: f64) -> Vec<f64> {
        let Some(last) = self.points.last() else {
            return Vec::new();
        };
        if t >= last.t {
            return last.q.clone();
        }
        let i = self.points.partition_point(|p| p.t <= t).max(1) - 1;
        let (p0, p1) = (&self.points[i], &self.points[i + 1]);
        let (v, a) = self.segments[i];
        let s = path_fraction(t - p0.t, p1.t - p0.t, v, a);
        p0.q.iter()
            .zip(&p1.q)
            .map(|(x, y)| x + s * (y - x))
            .collect()
    }
}

/// s(τ) of a rest-to-rest profile of duration T, peak speed v, acceleration a.
fn path_fraction(tau: f64, T: f64, v: f64, a: f64) -> f64 {
    if T <= 0.0 || a <= 0.0 {
        return 1.0;
    }
    let ta = v / a;
    let s = if tau < ta {
        0.5 * a * tau * tau
    } else if tau <= T - ta {
        0.5 * a * ta * ta + v * (tau - ta)
    } else {
        let r = T - tau;
        1.0 - 0.5 * a * r * r
    };
    s.clamp(0.0, 1.0)
}
