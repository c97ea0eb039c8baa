//! System identification of a [`MaxwellModel`] from a torque record: the thesis fits a 5th
//! order model to chirp data (§4.1.4) with MATLAB's System Identification Toolbox; here
//! the model is separable — linear in the stiffnesses, nonlinear in the relaxation times —
//! so the fit is variable projection (Golub–Pereyra): for given time constants the
//! stiffnesses are the linear least-squares solution (nalgebra's QR), and
//! Levenberg–Marquardt moves the logarithms of the time constants to minimise what is left.
//!
//! The Levenberg–Marquardt loop is written here (forty lines) rather than taken from the
//! `levenberg-marquardt` crate, which builds on nalgebra 0.34 while the workspace uses 0.35:
//! a second nalgebra for one small loop.

use crate::flexure::{Branch, MaxwellModel, branch_response};
use crate::{FrogError, TorqueRecord};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// What the fit is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FitOptions {
    /// Number of Maxwell branches (the model's order: as many poles and zeros).
    pub order: usize,
    /// Starting time constants, log-spaced between these (s).
    pub fastest: f64,
    pub slowest: f64,
    pub max_iterations: usize,
}

impl Default for FitOptions {
    /// 5 branches (the thesis's order) started from 0.5 s to 300 s, 200 iterations.
    fn default() -> Self {
        FitOptions {
            order: 5,
            fastest: 0.5,
            slowest: 300.0,
            max_iterations: 200,
        }
    }
}

/// A fitted model and how well it reproduces the record.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fit {
    pub model: MaxwellModel,
    /// Mean squared torque error over the record, N²·m².
    pub mse: f64,
    pub iterations: usize,
}

/// The regressor of the record's angles for time constants `taus`: columns θ − θ₀ and each
/// unit branch's stress.
fn regressor(dt: f64, angle: &[f64], taus: &[f64]) -> DMatrix<f64> {
    let n = angle.len();
    let mut a = DMatrix::<f64>::zeros(n, taus.len() + 1);
    let base = angle[0];
    for (k, x) in angle.iter().enumerate() {
        a[(k, 0)] = x - base;
    }
    for (j, tau) in taus.iter().enumerate() {
        for (k, s) in branch_response(*tau, dt, angle).into_iter().enumerate() {
            a[(k, j + 1)] = s;
        }
    }
    a
}

/// The least-squares solution of `a x ≈ y` over the columns `cols` (others zero), by QR;
/// None when those columns are dependent.
fn solve_on(a: &DMatrix<f64>, y: &DVector<f64>, cols: &[usize]) -> Option<DVector<f64>> {
    let sub = a.select_columns(cols);
    let qr = sub.qr();
    let r = qr.r();
    if r.diagonal().iter().any(|d| d.abs() < 1e-10) {
        return None;
    }
    // Qᵀy by the Householder reflections, without forming the tall Q.
    let mut qty = y.clone();
    qr.q_tr_mul(&mut qty);
    let z = r.solve_upper_triangular(&qty.rows(0, cols.len()).into_owned())?;
    let mut x = DVector::zeros(a.ncols());
    for (k, &c) in cols.iter().enumerate() {
        x[c] = z[k];
    }
    Some(x)
}

/// Non-negative least squares, min ‖a x − y‖ with x ≥ 0 (Lawson and Hanson's active set
/// method, 1974): a passive flexure's springs are all non-negative, and without the bound a
/// noisy record is fitted by pairs of huge branches of opposite signs.
fn nnls(a: &DMatrix<f64>, y: &DVector<f64>) -> Option<DVector<f64>> {
    let p = a.ncols();
    let all: Vec<usize> = (0..p).collect();
    if let Some(x) = solve_on(a, y, &all)
        && x.iter().all(|v| *v >= 0.0)
    {
        return Some(x);
    }
    let mut x = DVector::<f64>::zeros(p);
    let mut passive = vec![false; p];
    for _ in 0..3 * p {
        let w = a.transpose() * (y - a * &x);
        let Some(t) = (0..p)
            .filter(|&j| !passive[j] && w[j] > 1e-12 * w.amax().max(1e-300))
            .max_by(|&i, &j| w[i].total_cmp(&w[j]))
        else {
            break;
        };
        passive[t] = true;
        for _ in 0..3 * p {
            let cols: Vec<usize> = (0..p).filter(|&j| passive[j]).collect();
            let z = solve_on(a, y, &cols)?;
            if cols.iter().all(|&j| z[j] > 0.0) {
                x = z;
                break;
            }
            let alpha = cols
                .iter()
                .filter(|&&j| z[j] <= 0.0)
                .map(|&j| x[j] / (x[j] - z[j]))
                .fold(1.0, f64::min);
            x += (z - &x) * alpha;
            for j in 0..p {
                if passive[j] && x[j] <= 1e-15 {
                    passive[j] = false;
                    x[j] = 0.0;
                }
            }
        }
    }
    Some(x)
}

/// Stiffnesses (k_∞ then each branch's, all ≥ 0) and residual for time constants
/// `exp(u)`; None when the columns are dependent (two equal time constants).
fn project(r: &TorqueRecord, u: &[f64]) -> Option<(DVector<f64>, DVector<f64>)> {
    let taus: Vec<f64> = u.iter().map(|x| x.exp()).collect();
    let a = regressor(r.dt, &r.angle, &taus);
    let y = DVector::from_iterator(r.torque.len(), r.torque.iter().map(|t| t - r.torque[0]));
    // Columns scaled to unit norm: the branches' magnitudes differ by orders.
    let norms: Vec<f64> = a.column_iter().map(|c| c.norm().max(1e-300)).collect();
    let mut scaled = a.clone();
    for (j, n) in norms.iter().enumerate() {
        scaled.column_mut(j).scale_mut(1.0 / n);
    }
    let mut k = nnls(&scaled, &y)?;
    for (j, n) in norms.iter().enumerate() {
        k[j] /= n;
    }
    let residual = y - a * &k;
    Some((k, residual))
}

/// Fits `options.order` branches to `record` (see the module docs). Errors: a record too
/// short for the order, or a fit that cannot start.
pub fn fit(record: &TorqueRecord, options: &FitOptions) -> Result<Fit, FrogError> {
    let n = options.order;
    if n == 0 || n > 12 {
        return Err(FrogError::Option(format!(
            "order {n}: give 1 to 12 branches"
        )));
    }
    if !(options.fastest > 0.0 && options.slowest > options.fastest && options.slowest.is_finite())
    {
        return Err(FrogError::Option(
            "time constants: need 0 < fastest < slowest".into(),
        ));
    }
    if record.angle.len() < 4 * (n + 1) {
        return Err(FrogError::Option(format!(
            "{} samples are too few for {n} branches",
            record.angle.len()
        )));
    }
    let (lo, hi) = (options.fastest.ln(), options.slowest.ln());
    let u_min = (2.0 * record.dt).ln();
    let u_max = (0.5 * record.dt * record.angle.len() as f64)
        .ln()
        .max(u_min);
    let mut u: Vec<f64> = (0..n)
        .map(|i| (lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64).clamp(u_min, u_max))
        .collect();
    let cost = |u: &[f64]| project(record, u).map(|(_, r)| r.norm_squared());
    let mut c = cost(&u)
        .ok_or_else(|| FrogError::Option("the starting time constants are degenerate".into()))?;
    let mut lambda = 1e-3;
    let mut iterations = 0;
    for _ in 0..options.max_iterations {
        iterations += 1;
        let Some((_, r)) = project(record, &u) else {
            break;
        };
        // Forward-difference Jacobian of the projected residual in u.
        let h = 1e-6;
        let mut j = DMatrix::<f64>::zeros(r.len(), n);
        for i in 0..n {
            let mut v = u.clone();
            v[i] += h;
            let Some((_, rv)) = project(record, &v) else {
                continue;
            };
            j.set_column(i, &((rv - &r) / h));
        }
        let jtj = j.transpose() * &j;
        let g = j.transpose() * &r;
        let mut improved = false;
        while lambda < 1e12 {
            let mut m = jtj.clone();
            for d in 0..n {
                m[(d, d)] += lambda * jtj[(d, d)].max(1e-12);
            }
            let Some(step) = m.lu().solve(&(-&g)) else {
                break;
            };
            // Time constants stay within what the record can show: from two samples to half
            // its length.
            let next: Vec<f64> = u
                .iter()
                .zip(step.iter())
                .map(|(a, s)| (a + s).clamp(u_min, u_max))
                .collect();
            match cost(&next) {
                Some(cn) if cn < c => {
                    let rel = (c - cn) / c.max(1e-300);
                    u = next;
                    c = cn;
                    lambda = (lambda / 3.0).max(1e-12);
                    // Converged when a step gains less than a part in 10⁶ of the cost or
                    // moves no time constant by 0.01 %.
                    improved = rel > 1e-6 && step.amax() > 1e-4;
                    break;
                }
                _ => lambda *= 4.0,
            }
        }
        if !improved {
            break;
        }
    }
    let (k, r) = project(record, &u)
        .ok_or_else(|| FrogError::Option("the fit ended on degenerate time constants".into()))?;
    let model = MaxwellModel {
        k_inf: k[0],
        // A branch the non-negative solution set to zero adds nothing (its pole and zero
        // coincide): left out, so the model's order is what the data supported.
        branches: (0..n)
            .filter(|&i| k[i + 1] > 0.0)
            .map(|i| Branch {
                stiffness: k[i + 1],
                time_constant: u[i].exp(),
            })
            .collect(),
    }
    .sorted();
    Ok(Fit {
        model,
        mse: r.norm_squared() / r.len() as f64,
        iterations,
    })
}
