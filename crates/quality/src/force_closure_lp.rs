//! An exact force-closure test by linear programming, independent of any hull.
//!
//! The origin is strictly inside conv(W) if and only if W spans R⁶ (rank 6) and some
//! strictly positive combination of the wrenches is zero (W positively spans R⁶; Murray,
//! Li and Sastry, "A Mathematical Introduction to Robotic Manipulation", §5.4). The LP
//!
//! ```text
//! maximise t  subject to  Σ λ_i w_i = 0,  Σ λ_i = 1,  λ_i ≥ t ≥ 0
//! ```
//!
//! has optimum `t* > 0` exactly when such a combination exists; `t*` (at most 1/N) is a
//! margin: how far the weakest wrench is from being unnecessary. It is solved in the
//! substituted form `λ_i = t + s_i`, `s_i ≥ 0` (7 equality rows plus sign constraints) by
//! the Clarabel interior-point solver, to about 1e-8. (microlp's dual simplex failed
//! numerically on a share of ordinary grasps, so it is not used.)

use crate::wrench::{Wrench, wrench_rank};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};

/// Result of [`force_closure_lp`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LpForceClosure {
    /// Rank of the wrench set.
    pub rank: usize,
    /// The LP optimum `t*` (≤ 1/N); `None` when the origin is not in the hull at all (the
    /// LP is infeasible).
    pub margin: Option<f64>,
}

impl LpForceClosure {
    /// Force closure: rank 6 and a positive margin above `tol`.
    pub fn is_force_closure(&self, tol: f64) -> bool {
        self.rank == 6 && self.margin.is_some_and(|t| t > tol)
    }
}

/// Solves the positive-spanning LP. `None` if the solver fails numerically or the input is
/// not finite.
pub fn force_closure_lp(wrenches: &[Wrench]) -> Option<LpForceClosure> {
    if wrenches.is_empty() || wrenches.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let rank = wrench_rank(wrenches);
    let n = wrenches.len();
    // Variables x = [s_1 … s_N, t]; minimise −t.
    let cols = n + 1;
    let mut q = vec![0.0; cols];
    q[n] = -1.0;
    // Rows 0..6: Σ s_i w_ik + t Σ_i w_ik = 0; row 6: Σ s_i + N t = 1 (zero cone).
    // Rows 7..7+N: −s_i ≤ 0; row 7+N: −t ≤ 0; row 8+N: t ≤ 1 (non-negative cone).
    let rows = 7 + n + 2;
    let mut dense = vec![vec![0.0; cols]; rows];
    for (i, w) in wrenches.iter().enumerate() {
        for k in 0..6 {
            dense[k][i] = w[k];
            dense[k][n] += w[k];
        }
        dense[6][i] = 1.0;
        dense[7 + i][i] = -1.0;
    }
    dense[6][n] = n as f64;
    dense[7 + n][n] = -1.0;
    dense[8 + n][n] = 1.0;
    let mut b = vec![0.0; rows];
    b[6] = 1.0;
    b[8 + n] = 1.0;
    let a = CscMatrix::from(&dense);
    let p = CscMatrix::<f64>::zeros((cols, cols));
    let cones = [ZeroConeT(7), NonnegativeConeT(n + 2)];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(200)
        .build()
        .ok()?;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Some(LpForceClosure {
            rank,
            margin: Some(solver.solution.x[n]),
        }),
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Some(LpForceClosure { rank, margin: None })
        }
        _ => None,
    }
}
