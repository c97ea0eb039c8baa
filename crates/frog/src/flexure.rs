//! The flexure joint as a linear viscoelastic torsion spring: the Generalized Maxwell
//! model the BOP/FROG thesis fits (§4.1.4), an equilibrium spring `k_∞` beside N
//! spring–dashpot (Maxwell) branches,
//!
//! ```text
//! τ(t) = k_∞ θ(t) + Σ_i σ_i(t),    dσ_i/dt = k_i dθ/dt − σ_i / T_i,
//! G(s) = τ(s)/θ(s) = k_∞ + Σ_i k_i s / (s + 1/T_i)
//! ```
//!
//! with θ the flexure angle (rad), τ the torque it resists with (N·m), k_i (N·m/rad) and
//! T_i (s) each branch's stiffness and relaxation time. G has N poles (−1/T_i) and N
//! zeros, the "equal numbers of poles and zeros" of the thesis; the relaxation modulus
//! (the torque after a unit step) is k_∞ + Σ k_i e^{−t/T_i}, a Prony series.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// One Maxwell branch: a spring of `stiffness` (N·m/rad) in series with a dashpot, relaxing
/// with `time_constant` (s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Branch {
    pub stiffness: f64,
    pub time_constant: f64,
}

/// A Generalized Maxwell flexure: `k_inf` (N·m/rad) and its branches, slowest last.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaxwellModel {
    pub k_inf: f64,
    pub branches: Vec<Branch>,
}

impl MaxwellModel {
    /// The reference flexure of graspkit's FROG (an assumption, the thesis gives no
    /// parameters): five branches from 0.7 s to 100 s (the thesis's step test ran "roughly
    /// 5x the longest time constant", 500 s), stiffnesses chosen so that after a 1.5 s ramp
    /// to 40° the torque relaxes to ≈ 60 % in 500 s, as the thesis's fitted model predicts;
    /// 0.048 N·m/rad instantaneous, 0.024 at equilibrium (≈ 0.03 N·m at 45°).
    pub fn frog_reference() -> MaxwellModel {
        let b = |stiffness, time_constant| Branch {
            stiffness,
            time_constant,
        };
        MaxwellModel {
            k_inf: 0.024,
            branches: vec![
                b(0.008, 0.7),
                b(0.005, 3.5),
                b(0.004, 12.0),
                b(0.004, 35.0),
                b(0.003, 100.0),
            ],
        }
    }

    /// The same branches ordered by time constant (fastest first).
    pub fn sorted(mut self) -> MaxwellModel {
        self.branches
            .sort_by(|a, b| a.time_constant.total_cmp(&b.time_constant));
        self
    }

    /// Torque (N·m) of a step's first instant per radian: k_∞ + Σ k_i.
    pub fn instantaneous_stiffness(&self) -> f64 {
        self.k_inf + self.branches.iter().map(|b| b.stiffness).sum::<f64>()
    }

    /// The torque (N·m) at each sample of `angle` (rad, sampled every `dt` s), starting
    /// relaxed at `angle[0]` (no branch stress) and with the angle linear between samples
    /// (the exact response of each branch to such a ramp).
    pub fn torque(&self, dt: f64, angle: &[f64]) -> Vec<f64> {
        let mut out: Vec<f64> = angle.iter().map(|a| self.k_inf * a).collect();
        let base = angle.first().copied().unwrap_or(0.0);
        out.iter_mut().for_each(|t| *t -= self.k_inf * base);
        for b in &self.branches {
            for (o, s) in out
                .iter_mut()
                .zip(branch_response(b.time_constant, dt, angle))
            {
                *o += b.stiffness * s;
            }
        }
        out
    }

    /// Poles of G(s) (1/s): −1/T_i, fastest first.
    pub fn poles(&self) -> Vec<f64> {
        let mut p: Vec<f64> = self
            .branches
            .iter()
            .map(|b| -1.0 / b.time_constant)
            .collect();
        p.sort_by(|a, b| a.total_cmp(b));
        p
    }

    /// Zeros of G(s) (1/s), fastest first: the roots of k_∞ Π(s + a_j) + Σ_i k_i s
    /// Π_{j≠i}(s + a_j) with a_j = 1/T_j, from the eigenvalues of the polynomial's companion
    /// matrix. With positive stiffnesses they are real and interlace the poles.
    pub fn zeros(&self) -> Vec<f64> {
        let a: Vec<f64> = self
            .branches
            .iter()
            .map(|b| 1.0 / b.time_constant)
            .collect();
        // Coefficients, constant term first.
        let mut num = poly_from_roots(&a.iter().map(|x| -x).collect::<Vec<_>>());
        num.iter_mut().for_each(|c| *c *= self.k_inf);
        for (i, b) in self.branches.iter().enumerate() {
            let others: Vec<f64> = a
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, x)| -x)
                .collect();
            let term = poly_from_roots(&others);
            // × k_i s: shifted up one degree.
            for (d, c) in term.iter().enumerate() {
                num[d + 1] += b.stiffness * c;
            }
        }
        let mut z = real_roots(&num);
        z.sort_by(|a, b| a.total_cmp(b));
        z
    }
}

/// The unit-stiffness branch stress (rad) at each sample: exact for an angle linear between
/// samples, σ[n] = e^{−h/T} σ[n−1] + (T/h)(1 − e^{−h/T}) (θ[n] − θ[n−1]).
pub(crate) fn branch_response(time_constant: f64, dt: f64, angle: &[f64]) -> Vec<f64> {
    let decay = (-dt / time_constant).exp();
    let gain = (time_constant / dt) * -(-dt / time_constant).exp_m1();
    let mut s = 0.0;
    let mut out = Vec::with_capacity(angle.len());
    let mut last = angle.first().copied().unwrap_or(0.0);
    for &a in angle {
        s = decay * s + gain * (a - last);
        last = a;
        out.push(s);
    }
    out
}

/// Coefficients (constant first) of Π (s − r).
fn poly_from_roots(roots: &[f64]) -> Vec<f64> {
    let mut c = vec![1.0];
    for r in roots {
        let mut next = vec![0.0; c.len() + 1];
        for (d, x) in c.iter().enumerate() {
            next[d + 1] += x;
            next[d] -= r * x;
        }
        c = next;
    }
    c
}

/// The real parts of the roots of the polynomial with coefficients `c` (constant first):
/// eigenvalues of its companion matrix (nalgebra).
fn real_roots(c: &[f64]) -> Vec<f64> {
    let n = c.len() - 1;
    if n == 0 || c[n] == 0.0 {
        return Vec::new();
    }
    let mut m = DMatrix::<f64>::zeros(n, n);
    for i in 1..n {
        m[(i, i - 1)] = 1.0;
    }
    for i in 0..n {
        m[(i, n - 1)] = -c[i] / c[n];
    }
    m.complex_eigenvalues().iter().map(|z| z.re).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_starts_at_the_instantaneous_stiffness_and_relaxes_to_k_inf() {
        let m = MaxwellModel::frog_reference();
        let dt = 0.01;
        // A step over one sample to 0.5 rad, held for 2000 s.
        let mut angle = vec![0.0, 0.5];
        angle.resize(200_001, 0.5);
        let t = m.torque(dt, &angle);
        // One sample into the ramp the fastest branch has barely relaxed.
        let first = m.instantaneous_stiffness() * 0.5;
        assert!((t[1] - first).abs() < 0.01 * first, "{} vs {first}", t[1]);
        // The Prony series at 100 s (within the piecewise-linear step's half sample).
        let at = |s: f64| {
            0.5 * (m.k_inf
                + m.branches
                    .iter()
                    .map(|b| b.stiffness * (-(s - dt / 2.0) / b.time_constant).exp())
                    .sum::<f64>())
        };
        let k = 10_001;
        let s = k as f64 * dt;
        assert!((t[k] - at(s)).abs() < 1e-6, "{} vs {}", t[k], at(s));
        assert!((t[200_000] - 0.5 * m.k_inf).abs() < 1e-8);
    }

    #[test]
    fn poles_and_zeros_interlace_and_give_back_the_stiffnesses() {
        let m = MaxwellModel::frog_reference();
        let (p, z) = (m.poles(), m.zeros());
        assert_eq!((p.len(), z.len()), (5, 5));
        // −1/0.7 < z0 < −1/3.5 < z1 < … : each zero between two poles, the last above the
        // slowest pole.
        for i in 0..5 {
            assert!(z[i] > p[i], "zero {i} {} above pole {}", z[i], p[i]);
            if i + 1 < 5 {
                assert!(z[i] < p[i + 1], "zero {i} {} below pole {}", z[i], p[i + 1]);
            }
        }
        // G(0) = k_∞ = k_∞ Π z / Π p · (k_inst / k_∞): the gains at 0 and ∞ agree.
        let ratio: f64 = z.iter().zip(&p).map(|(z, p)| z / p).product();
        assert!((ratio * m.instantaneous_stiffness() - m.k_inf).abs() < 1e-9 * m.k_inf);
    }
}
