//! The minimisers the planners share, both over a box of variables:
//!
//! - [`anneal`]: simulated annealing with Ingber's very fast re-annealing schedule, as
//!   GraspIt!'s solver (which the Velvet Fingers paper's Algorithm 1 and the EigenGrasp
//!   planner use):
//!   - temperature T(k) = T0 · exp(−c · k^(1/D)), k counting from K0;
//!   - neighbour: each variable moves by its largest jump times
//!     y = sign(u − ½) · T · ((1 + 1/T)^|2u − 1| − 1), u ~ U(0, 1) (heavy-tailed: most
//!     moves are small, a few span the range); out-of-range values are drawn again, then
//!     clamped; circular variables (angles) wrap;
//!   - Metropolis acceptance: a worse state is taken when exp((E_cur − E_new)·ε / T) >
//!     U(0, 1), ε the error scaling; states the energy refuses (collisions) are rejected.
//! - [`nelder_mead`]: a bounded Nelder–Mead simplex, the deterministic alternative.
//!
//! Hand-written: a few variables, a fixed evaluation budget, box constraints, seeded
//! streams and an energy that may stop early are all this needs; the optimisation crates
//! evaluated (argmin) bring a framework and no bounded simplex or Ingber schedule.

use crate::bounds::{count, positive, within};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Ingber's schedule and the Metropolis test's scaling. [`Schedule::graspit`] is GraspIt!'s
/// ANNEAL_DEFAULT (T0 = 1e6, K0 = 30000, c = 7, D = 8, ε = 1e-6) over its 70,000 steps.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Schedule {
    /// Schedule steps a run spans: step i of n uses the temperature of schedule step
    /// K0 + i · span / n, so a short run still cools over GraspIt!'s whole range.
    pub schedule_span: u64,
    /// Starting temperature T0.
    pub t0: f64,
    /// Starting step K0.
    pub k0: u64,
    /// Schedule constant c and dimension D for neighbour generation.
    pub neighbour_c: f64,
    pub neighbour_dims: f64,
    /// Schedule constant c and dimension D for acceptance.
    pub error_c: f64,
    pub error_dims: f64,
    /// Multiplies every variable's largest jump.
    pub neighbour_adjust: f64,
    /// Error scaling ε: energies are multiplied by it before the Metropolis test.
    pub error_adjust: f64,
}

impl Schedule {
    /// Most steps a schedule may span (GraspIt! uses 70,000).
    pub const MAX_STEPS: u64 = 10_000_000;

    pub fn graspit() -> Schedule {
        Schedule {
            schedule_span: 70_000,
            t0: 1e6,
            k0: 30_000,
            neighbour_c: 7.0,
            neighbour_dims: 8.0,
            error_c: 7.0,
            error_dims: 8.0,
            neighbour_adjust: 1.0,
            error_adjust: 1e-6,
        }
    }

    /// `Err` naming the first field out of its range.
    pub fn check(&self) -> Result<(), crate::PlannerError> {
        count("schedule_span", self.schedule_span, 1, Self::MAX_STEPS)?;
        positive("t0", self.t0, 1e12)?;
        count("k0", self.k0, 0, u64::from(u32::MAX))?;
        within("neighbour_c", self.neighbour_c, 0.0, 1e3)?;
        within("error_c", self.error_c, 0.0, 1e3)?;
        positive("neighbour_dims", self.neighbour_dims, 1e3)?;
        positive("error_dims", self.error_dims, 1e3)?;
        positive("neighbour_adjust", self.neighbour_adjust, 1e3)?;
        positive("error_adjust", self.error_adjust, 1e12)
    }

    fn temperature(&self, c: f64, dims: f64, k: u64) -> f64 {
        self.t0 * (-c * (k as f64).powf(1.0 / dims)).exp()
    }
}

impl Default for Schedule {
    fn default() -> Self {
        Schedule::graspit()
    }
}

/// One search variable: range, largest jump, and whether it wraps.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Variable {
    pub lo: f64,
    pub hi: f64,
    pub jump: f64,
    pub circular: bool,
}

impl Variable {
    /// A bounded, non-wrapping variable in `lo..=hi` whose largest jump spans the range.
    pub fn bounded(lo: f64, hi: f64) -> Variable {
        Variable {
            lo,
            hi,
            jump: hi - lo,
            circular: false,
        }
    }
}

/// A state's energy for a minimiser: None when the state is refused; `rejects` as in
/// [`Energy`].
pub(crate) type StateEnergy<'a> = dyn Fn(&[f64], &dyn Fn(f64) -> bool) -> Option<f64> + 'a;

/// The energy of a state for [`anneal`]: None when the state is refused (in collision) or
/// when `rejects` (monotone in the energy) says yes to it or to a lower bound of it, so
/// the energy may stop summing early with the same decisions as the full sum.
pub(crate) type Energy<'a> = dyn FnMut(&[f64], &dyn Fn(f64) -> bool) -> Option<f64> + 'a;

/// Anneals for `steps` steps from `start`: a state and its energy (the start's, or a value
/// worse than any state's when the start is refused), calling `accepted` with every state
/// taken and its energy. The random draws depend only on `rng`'s stream, so a seeded run
/// repeats.
pub(crate) fn anneal(
    schedule: &Schedule,
    steps: u64,
    vars: &[Variable],
    start: (Vec<f64>, f64),
    rng: &mut ChaCha8Rng,
    energy: &mut Energy,
    accepted: &mut dyn FnMut(&[f64], f64),
) {
    let o = schedule;
    let (mut x, mut e) = start;
    let mut y = x.clone();
    for step in 0..steps {
        let k = o.k0 + (step as u128 * o.schedule_span as u128 / steps as u128) as u64;
        let t_move = o.temperature(o.neighbour_c, o.neighbour_dims, k);
        let t_accept = o.temperature(o.error_c, o.error_dims, k);
        for ((yi, &xi), var) in y.iter_mut().zip(&x).zip(vars) {
            let mut v = xi + var.jump * o.neighbour_adjust * ingber_step(rng, t_move);
            if var.circular {
                v = wrap(v, var.lo, var.hi);
            } else {
                // Draw again a few times, then settle on the bound.
                let mut tries = 0;
                while !(var.lo..=var.hi).contains(&v) && tries < 8 {
                    v = xi + var.jump * o.neighbour_adjust * ingber_step(rng, t_move);
                    tries += 1;
                }
                v = v.clamp(var.lo, var.hi);
            }
            *yi = v;
        }
        let u: f64 = rng.random();
        let rejects =
            |e_new: f64| !(e_new < e || ((e - e_new) * o.error_adjust / t_accept).exp() > u);
        if let Some(e_new) = energy(&y, &rejects) {
            std::mem::swap(&mut x, &mut y);
            e = e_new;
            accepted(&x, e);
        }
    }
}

/// Ingber's heavy-tailed step in [-1, 1] at temperature `t`.
fn ingber_step(rng: &mut ChaCha8Rng, t: f64) -> f64 {
    let u: f64 = rng.random();
    let sign = if u < 0.5 { -1.0 } else { 1.0 };
    sign * t * ((1.0 + 1.0 / t).powf((2.0 * u - 1.0).abs()) - 1.0)
}

fn wrap(v: f64, lo: f64, hi: f64) -> f64 {
    lo + (v - lo).rem_euclid(hi - lo)
}

/// Bounded Nelder–Mead (reflection 1, expansion 2, contraction ½, shrink ½), every point
/// clamped into the box `lo..=hi`, for `budget` evaluations of `f`. Returns the best point
/// and its value.
pub(crate) fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> f64,
    start: &[f64],
    lo: &[f64],
    hi: &[f64],
    budget: usize,
) -> (Vec<f64>, f64) {
    let m = start.len();
    let clamp = |x: &mut Vec<f64>| {
        for k in 0..m {
            x[k] = x[k].clamp(lo[k], hi[k]);
        }
    };
    let mut evals = 0;
    let mut eval = |x: &[f64], evals: &mut usize| {
        *evals += 1;
        f(x)
    };
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(m + 1);
    simplex.push((start.to_vec(), eval(start, &mut evals)));
    for k in 0..m {
        let mut x = start.to_vec();
        let step = 0.5 * (hi[k] - lo[k]);
        x[k] = if x[k] + step <= hi[k] {
            x[k] + step
        } else {
            x[k] - step
        };
        clamp(&mut x);
        let e = eval(&x, &mut evals);
        simplex.push((x, e));
    }
    while evals < budget {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let worst = simplex[m].clone();
        let mut centroid = vec![0.0; m];
        for (x, _) in &simplex[..m] {
            for k in 0..m {
                centroid[k] += x[k] / m as f64;
            }
        }
        let along = |t: f64| {
            let mut x: Vec<f64> = (0..m)
                .map(|k| centroid[k] + t * (worst.0[k] - centroid[k]))
                .collect();
            clamp(&mut x);
            x
        };
        let xr = along(-1.0);
        let er = eval(&xr, &mut evals);
        if er < simplex[0].1 {
            let xe = along(-2.0);
            let ee = eval(&xe, &mut evals);
            simplex[m] = if ee < er { (xe, ee) } else { (xr, er) };
        } else if er < simplex[m - 1].1 {
            simplex[m] = (xr, er);
        } else {
            let xc = if er < worst.1 {
                along(-0.5)
            } else {
                along(0.5)
            };
            let ec = eval(&xc, &mut evals);
            if ec < worst.1.min(er) {
                simplex[m] = (xc, ec);
            } else {
                let best = simplex[0].0.clone();
                for s in simplex.iter_mut().skip(1) {
                    let mut x: Vec<f64> =
                        (0..m).map(|k| best[k] + 0.5 * (s.0[k] - best[k])).collect();
                    clamp(&mut x);
                    s.1 = eval(&x, &mut evals);
                    s.0 = x;
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex.swap_remove(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn nelder_mead_finds_a_bounded_minimum() {
        // Minimum of the bowl at (0.3, -2) lies outside the box in y: expect y on the bound.
        let mut f = |x: &[f64]| (x[0] - 0.3).powi(2) + (x[1] + 2.0).powi(2);
        let (x, e) = nelder_mead(&mut f, &[0.0, 0.0], &[-1.0, -1.0], &[1.0, 1.0], 200);
        assert!((x[0] - 0.3).abs() < 1e-3, "{x:?}");
        assert!((x[1] + 1.0).abs() < 1e-3, "{x:?}");
        assert!((e - 1.0).abs() < 1e-5);
    }

    fn box_vars() -> Vec<Variable> {
        vec![Variable::bounded(-1.0, 1.0); 2]
    }

    /// The best state [`anneal`] accepts on `f` from (0.9, 0.9), with the seed's stream.
    fn annealed(f: fn(&[f64]) -> f64, seed: u64, steps: u64) -> (Vec<f64>, f64) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut best = (vec![0.9, 0.9], f(&[0.9, 0.9]));
        let mut energy = |x: &[f64], rejects: &dyn Fn(f64) -> bool| {
            let e = f(x);
            (!rejects(e)).then_some(e)
        };
        let mut keep = |x: &[f64], e: f64| {
            if e < best.1 {
                best = (x.to_vec(), e);
            }
        };
        let start = vec![0.9, 0.9];
        let e0 = f(&start);
        let schedule = Schedule::graspit();
        anneal(
            &schedule,
            steps,
            &box_vars(),
            (start, e0),
            &mut rng,
            &mut energy,
            &mut keep,
        );
        best
    }

    #[test]
    fn annealing_finds_a_bounded_minimum_and_stays_in_the_box() {
        // The bowl's minimum (0.3, -2) is outside the box: the best state is on y = -1.
        let bowl = |x: &[f64]| (x[0] - 0.3).powi(2) + (x[1] + 2.0).powi(2);
        for seed in 0..5 {
            let (x, e) = annealed(bowl, seed, 2_000);
            assert!(x.iter().all(|v| (-1.0..=1.0).contains(v)), "{x:?}");
            // Within 1 % of the optimum's energy (1.0): |x − 0.3| ≤ 0.1, y on the bound.
            assert!(
                (x[0] - 0.3).abs() < 0.1 && (x[1] + 1.0).abs() < 0.01,
                "{x:?}"
            );
            assert!(e < 1.0 + 0.01, "seed {seed}: {e}");
        }
    }

    #[test]
    fn annealing_escapes_a_local_minimum_that_traps_the_simplex() {
        // Two wells: a shallow one next to the start (0.9, 0.9), the deep one at (-0.7, -0.7).
        let wells = |x: &[f64]| {
            let d = |c: f64| (x[0] - c).powi(2) + (x[1] - c).powi(2);
            -(-d(0.7) / 0.02).exp() - 3.0 * (-d(-0.7) / 0.02).exp()
        };
        let mut f = |x: &[f64]| wells(x);
        let (_, e_nm) = nelder_mead(&mut f, &[0.9, 0.9], &[-1.0, -1.0], &[1.0, 1.0], 400);
        assert!(e_nm > -1.5, "the simplex stays in the shallow well: {e_nm}");
        let found = (0..10)
            .filter(|&seed| annealed(wells, seed, 4_000).1 < -2.9)
            .count();
        assert!(
            found >= 8,
            "annealing reached the deep well in {found} of 10 runs"
        );
    }

    #[test]
    fn annealing_repeats_with_the_seed() {
        let bowl = |x: &[f64]| (x[0] - 0.3).powi(2) + x[1].powi(2);
        assert_eq!(annealed(bowl, 7, 500), annealed(bowl, 7, 500));
        assert_ne!(annealed(bowl, 7, 500), annealed(bowl, 8, 500));
    }
}
