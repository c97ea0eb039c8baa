//! The surface-normal-constrained planner (the Velvet Fingers paper, Algorithm 1), made for
//! underactuated grippers whose grasp depends on where along the fingers the object sits.
//!
//! For surface vertices taken without replacement (restart r takes the r-th vertex of a
//! seeded permutation; meshes with under 256 vertices are sampled uniformly by area): the approach axis z of G points along −n (n the vertex's outward
//! normal); the grasp frame starts at offset d0 along n, d0 being the mean height of the
//! chosen virtual contacts above G, so those contacts start on the surface; the initial
//! roll puts the lateral axis x of G normal to the object's largest principal direction
//! that is not parallel to the approach, plus φ0 = (j − 1)·2π/n_J for j = 1..n_J. From each
//! start, a bounded Nelder–Mead search minimises the contact energy E over the approach
//! offset d ∈ d0 ± Δd, roll φ ∈ φ0 ± Δφ, pitch ψ ∈ ±Δψ (about x of G) and the eigengrasp
//! amplitudes α within their bounds. Solutions with E ≤ E_max are closed and scored.

use crate::energy::{DEFAULT_DISTANCE_SCALE, contact_energy};
use crate::{PlanContext, Planner, RestartOutcome, restart_rng};
use graspkit_geometry::SurfaceSampler;
use graspkit_mechanics::collision::in_collision;
use graspkit_spatial::{Mat3, Vec3};
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

/// Settings (the paper's defaults where it gives them).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NormalOptions {
    /// Initial rolls per vertex, n_J.
    pub rolls: usize,
    /// Roll and pitch ranges about their starts, radians (±π/10).
    pub delta_roll: f64,
    pub delta_pitch: f64,
    /// Approach offset range about d0, as a fraction of the object's enclosing radius
    /// (the paper's ±0.4, here in units of that radius so it scales with the object).
    pub delta_offset: f64,
    /// Largest energy kept, E_max (20).
    pub max_energy: f64,
    /// Energy evaluations per Nelder–Mead search.
    pub evaluations: usize,
    /// The energy's distance scale s, metres.
    pub distance_scale: f64,
}

impl NormalOptions {
    /// `Err` naming the first option out of its range.
    pub fn check(&self) -> Result<(), crate::PlannerError> {
        use crate::bounds::{count, positive, within};
        count("rolls", self.rolls as u64, 1, 360)?;
        within("delta_roll", self.delta_roll, 0.0, PI)?;
        within("delta_pitch", self.delta_pitch, 0.0, PI)?;
        within("delta_offset", self.delta_offset, 0.0, 10.0)?;
        within("max_energy", self.max_energy, -1e12, 1e12)?;
        count("evaluations", self.evaluations as u64, 1, 1_000_000)?;
        positive("distance_scale", self.distance_scale, 10.0)
    }
}

impl Default for NormalOptions {
    fn default() -> Self {
        NormalOptions {
            rolls: 4,
            delta_roll: PI / 10.0,
            delta_pitch: PI / 10.0,
            delta_offset: 0.4,
            max_energy: 20.0,
            evaluations: 120,
            distance_scale: DEFAULT_DISTANCE_SCALE,
        }
    }
}

/// The normal-constrained planner.
pub struct NormalConstrained {
    pub options: NormalOptions,
}

/// Meshes with fewer vertices (a box has 8) are sampled uniformly by area instead, so the
/// planner still has starts to try.
const MIN_VERTICES: u64 = 256;

/// Energy given to states in collision: worse than any reachable contact energy.
const COLLIDING: f64 = 1e9;

/// The vertex of restart `r`: an affine permutation `(a r + b) mod n` with `a` coprime to
/// `n`, both from the seed, so vertices come without replacement in a seeded order at no
/// cost per restart.
fn vertex_of(seed: u64, r: u64, n: u64) -> u64 {
    let mix = |mut z: u64| {
        // SplitMix64's finaliser: spreads the seed's bits.
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d049bb133111eb);
        z ^ (z >> 31)
    };
    let gcd = |mut a: u64, mut b: u64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let mut a = mix(seed) % n;
    while gcd(a.max(1), n) != 1 {
        a += 1;
    }
    let b = mix(seed ^ 0x9e3779b97f4a7c15) % n;
    ((a.max(1) as u128 * r as u128 + b as u128) % n as u128) as u64
}

/// Bounded Nelder–Mead (reflection 1, expansion 2, contraction ½, shrink ½), every point
/// clamped into the box. Hand-written: four to six variables, a fixed evaluation budget
/// and box constraints are all this needs, and no maintained crate offers a bounded
/// variant without pulling in a framework.
fn nelder_mead(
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
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(m + 1);
    let mut evals = 0;
    let mut eval = |x: &[f64], evals: &mut usize| {
        *evals += 1;
        f(x)
    };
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

impl NormalConstrained {
    /// The mean height (z of G, metres) of the chosen virtual contacts at the open posture.
    fn contact_height(ctx: &PlanContext) -> f64 {
        let ps = ctx.open_contacts_in_G();
        ps.iter().map(|p| p.z).sum::<f64>() / ps.len().max(1) as f64
    }
}

impl Planner for NormalConstrained {
    fn name(&self) -> &'static str {
        "normal"
    }

    fn restart_limit(&self, ctx: &PlanContext) -> Option<u64> {
        let n = ctx.object.mesh.vertices().len() as u64;
        (n >= MIN_VERTICES).then_some(n)
    }

    fn restart(&self, ctx: &PlanContext, seed: u64, restart: u64) -> RestartOutcome {
        let o = &self.options;
        let mut out = RestartOutcome::default();
        let mesh = &ctx.object.mesh;
        let nv = mesh.vertices().len() as u64;
        if nv == 0 || (nv >= MIN_VERTICES && restart >= nv) {
            return out;
        }
        let (p, n) = if nv >= MIN_VERTICES {
            let v = vertex_of(seed, restart, nv) as usize;
            (mesh.vertices()[v], ctx.object.vertex_normals[v])
        } else {
            let s = SurfaceSampler::new(mesh).sample(&mut restart_rng(seed, restart));
            (s.point, s.normal)
        };
        if n == Vec3::ZERO {
            return out;
        }
        let z = -n;
        // The largest principal direction not (nearly) parallel to the approach.
        let axes = &ctx.object.axes.axes;
        let a = axes
            .iter()
            .copied()
            .find(|a| a.dot(z).abs() < 0.95)
            .unwrap_or(axes[2]);
        let x0 = z.cross(a).normalize();
        let R0 = Rotation::from_mat3(&Mat3::from_cols(x0, z.cross(x0), z));
        let d0 = Self::contact_height(ctx);
        let dd = o.delta_offset * ctx.object.bounding_radius;
        let eg = &ctx.gripper.eigengrasps();
        let mut lo = vec![d0 - dd, 0.0, -o.delta_pitch];
        let mut hi = vec![d0 + dd, 0.0, o.delta_pitch];
        lo.extend(eg.bounds.iter().map(|&(l, _)| l));
        hi.extend(eg.bounds.iter().map(|&(_, h)| h));
        let object = &ctx.object.query;
        for j in 0..o.rolls.max(1) {
            let phi0 = j as f64 * 2.0 * PI / o.rolls.max(1) as f64;
            lo[1] = phi0 - o.delta_roll;
            hi[1] = phi0 + o.delta_roll;
            let decode = |x: &[f64]| {
                let rotation = R0
                    * Rotation::from_axis_angle(Vec3::Z, x[1])
                    * Rotation::from_axis_angle(Vec3::X, x[2]);
                (
                    Pose::from_parts(p + x[0] * n, rotation),
                    ctx.gripper.posture(&x[3..]),
                )
            };
            let mut energy = |x: &[f64]| {
                let (X_OG, q) = decode(x);
                if in_collision(ctx.gripper, &X_OG, &q, object) {
                    return COLLIDING;
                }
                contact_energy(
                    ctx.gripper,
                    object,
                    &X_OG,
                    &q,
                    &ctx.contacts,
                    o.distance_scale,
                )
            };
            // The hand starts open: each amplitude at the bound its closing moves away from.
            let mut start = vec![d0, phi0, 0.0];
            start.extend(eg.basis.iter().zip(&eg.bounds).map(|(e, &(l, h))| {
                let closing: f64 = e
                    .iter()
                    .zip(ctx.gripper.joints())
                    .map(|(w, j)| w * j.closing_velocity)
                    .sum();
                if closing > 0.0 { l } else { h }
            }));
            for k in 0..start.len() {
                start[k] = start[k].clamp(lo[k], hi[k]);
            }
            let (x, e) = nelder_mead(&mut energy, &start, &lo, &hi, o.evaluations);
            if e > o.max_energy {
                continue;
            }
            let (X_OG, q) = decode(&x);
            out.candidates += 1;
            if let Some(g) = ctx.close_and_score(&X_OG, &q, Some(e), self.name(), seed, restart) {
                out.grasps.push(g);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_order_is_a_permutation() {
        for n in [1u64, 2, 7, 12, 97, 1000] {
            for seed in [0u64, 1, 42] {
                let mut seen: Vec<u64> = (0..n).map(|r| vertex_of(seed, r, n)).collect();
                seen.sort();
                assert_eq!(seen, (0..n).collect::<Vec<_>>(), "n {n} seed {seed}");
            }
        }
    }

    #[test]
    fn nelder_mead_finds_a_bounded_minimum() {
        // Minimum of the bowl at (0.3, -2) lies outside the box in y: expect y on the bound.
        let mut f = |x: &[f64]| (x[0] - 0.3).powi(2) + (x[1] + 2.0).powi(2);
        let (x, e) = nelder_mead(&mut f, &[0.0, 0.0], &[-1.0, -1.0], &[1.0, 1.0], 200);
        assert!((x[0] - 0.3).abs() < 1e-3, "{x:?}");
        assert!((x[1] + 1.0).abs() < 1e-3, "{x:?}");
        assert!((e - 1.0).abs() < 1e-5);
    }
}
