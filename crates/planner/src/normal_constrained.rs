//! The surface-normal-constrained planner (the Velvet Fingers paper, Algorithm 1), made for
//! underactuated grippers whose grasp depends on where along the fingers the object sits.
//!
//! For surface vertices taken without replacement (restart r takes the r-th vertex of a
//! seeded permutation; meshes with under 256 vertices are sampled uniformly by area): the
//! approach axis z of G points along −n (n the vertex's outward normal); the grasp frame
//! starts at offset d0 along n, d0 being the mean height of the chosen virtual contacts
//! above G, so those contacts start on the surface; the initial roll puts the lateral axis
//! x of G normal to the object's largest principal direction that is not parallel to the
//! approach, plus φ0 = (j − 1)·2π/n_J for j = 1..n_J. From each start, a box-constrained
//! search (simulated annealing as the paper's GraspIt! solver, or Nelder–Mead) minimises
//! the contact energy E (Eq. 1) over the four decision variables: the approach offset
//! d ∈ d0 ± Δd, roll φ ∈ φ0 ± Δφ, pitch ψ ∈ ±Δψ (about x of G) and the eigengrasp
//! amplitudes (the Velvet's one proximal angle α) within their bounds. The hand is the
//! paper's planning model: underactuated joints held by springs at rest (extended distal
//! links, [`graspkit_gripper::Gripper::approach_posture`]); solutions with E ≤ E_max are
//! closed from the coupled posture at the same α (graspkit's closing model of the
//! underactuated fingers, as the paper relies on the real mechanism) and scored; the
//! pre-shape (α) is kept with the grasp.

use crate::energy::{DEFAULT_DISTANCE_SCALE, contact_energy_unless};
use crate::optimize::{Schedule, StateEnergy, Variable, anneal, nelder_mead};
use crate::{PlanContext, Planner, RestartOutcome, restart_rng};
use graspkit_geometry::SurfaceSampler;
use graspkit_mechanics::collision::in_collision;
use graspkit_spatial::{Mat3, Vec3};
use graspkit_spatial::{Pose, Rotation};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// The minimiser of each search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Optimizer {
    /// Simulated annealing with box constraints, as the paper (GraspIt!'s solver).
    #[default]
    Annealing,
    /// Bounded Nelder–Mead: deterministic, greedy.
    NelderMead,
}

/// Settings: Table I of the paper where it gives them.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NormalOptions {
    /// Initial rolls per vertex, n_J (4).
    pub rolls: usize,
    /// Roll and pitch ranges about their starts, radians (Δφ = Δψ = ±π/10).
    pub delta_roll: f64,
    pub delta_pitch: f64,
    /// Approach offset range about d0, metres (Δd = ±0.4), clamped to the object's
    /// reach: at most one enclosing-sphere diameter either way, past which the contacts
    /// are through the object or a diameter away from it.
    pub delta_offset: f64,
    /// Largest energy kept, E_max (20).
    pub max_energy: f64,
    /// The minimiser.
    pub optimizer: Optimizer,
    /// Energy evaluations per search (annealing steps, or Nelder–Mead evaluations).
    pub evaluations: usize,
    /// The annealing schedule (GraspIt!'s, spread over `evaluations` steps).
    pub schedule: Schedule,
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
        self.schedule.check()?;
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
            optimizer: Optimizer::Annealing,
            evaluations: DEFAULT_EVALUATIONS,
            schedule: Schedule::graspit(),
            distance_scale: DEFAULT_DISTANCE_SCALE,
        }
    }
}

/// Energy evaluations per search by default (see `docs/velvet-planner.md` for the budget
/// study that chose it).
pub const DEFAULT_EVALUATIONS: usize = 120;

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

impl NormalConstrained {
    /// The mean height (z of G, metres) of the chosen virtual contacts at the open posture.
    fn contact_height(ctx: &PlanContext) -> f64 {
        let ps = ctx.open_contacts_in_G();
        ps.iter().map(|p| p.z).sum::<f64>() / ps.len().max(1) as f64
    }

    /// Restart `restart`'s surface point and outward normal in O: a vertex taken without
    /// replacement, or an area sample on meshes with few vertices.
    fn surface_point(
        ctx: &PlanContext,
        seed: u64,
        restart: u64,
        rng: &mut ChaCha8Rng,
    ) -> Option<(Vec3, Vec3)> {
        let mesh = &ctx.object.mesh;
        let nv = mesh.vertices().len() as u64;
        if nv == 0 || (nv >= MIN_VERTICES && restart >= nv) {
            return None;
        }
        let (p, n) = if nv >= MIN_VERTICES {
            let v = vertex_of(seed, restart, nv) as usize;
            (mesh.vertices()[v], ctx.object.vertex_normals[v])
        } else {
            let s = SurfaceSampler::new(mesh).sample(rng);
            (s.point, s.normal)
        };
        (n != Vec3::ZERO).then_some((p, n))
    }

    /// The start orientation of G in O for approach along −n: x of G normal to the
    /// object's largest principal direction not (nearly) parallel to the approach.
    fn start_rotation(ctx: &PlanContext, n: Vec3) -> Rotation {
        let z = -n;
        let axes = &ctx.object.axes.axes;
        let a = axes
            .iter()
            .copied()
            .find(|a| a.dot(z).abs() < 0.95)
            .unwrap_or(axes[2]);
        let x0 = z.cross(a).normalize();
        Rotation::from_mat3(&Mat3::from_cols(x0, z.cross(x0), z))
    }

    /// Minimises `energy` (None: in collision) over the box from `start` with the chosen
    /// optimizer; the best collision-free state and its energy.
    fn minimise(
        &self,
        energy: &StateEnergy,
        start: &[f64],
        lo: &[f64],
        hi: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> Option<(Vec<f64>, f64)> {
        let o = &self.options;
        match o.optimizer {
            Optimizer::NelderMead => {
                let mut f = |x: &[f64]| energy(x, &|_| false).unwrap_or(COLLIDING);
                let (x, e) = nelder_mead(&mut f, start, lo, hi, o.evaluations);
                (e < COLLIDING).then_some((x, e))
            }
            Optimizer::Annealing => {
                let vars: Vec<Variable> = lo
                    .iter()
                    .zip(hi)
                    .map(|(&lo, &hi)| Variable::bounded(lo, hi))
                    .collect();
                let e0 = energy(start, &|_| false);
                let mut best = e0.map(|e| (start.to_vec(), e));
                let mut keep = |x: &[f64], e: f64| {
                    if best.as_ref().is_none_or(|b| e < b.1) {
                        best = Some((x.to_vec(), e));
                    }
                };
                let mut energy = |x: &[f64], rejects: &dyn Fn(f64) -> bool| energy(x, rejects);
                let steps = o.evaluations as u64;
                let (x0, e0) = (start.to_vec(), e0.unwrap_or(COLLIDING));
                anneal(
                    &o.schedule,
                    steps,
                    &vars,
                    (x0, e0),
                    rng,
                    &mut energy,
                    &mut keep,
                );
                best
            }
        }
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
        let mut rng = restart_rng(seed, restart);
        let Some((p, n)) = Self::surface_point(ctx, seed, restart, &mut rng) else {
            return out;
        };
        let R0 = Self::start_rotation(ctx, n);
        let d0 = Self::contact_height(ctx);
        let dd = o.delta_offset.min(2.0 * ctx.object.bounding_radius);
        let eg = &ctx.gripper.eigengrasps();
        let mut lo = vec![d0 - dd, 0.0, -o.delta_pitch];
        let mut hi = vec![d0 + dd, 0.0, o.delta_pitch];
        lo.extend(eg.bounds.iter().map(|&(l, _)| l));
        hi.extend(eg.bounds.iter().map(|&(_, h)| h));
        let object = &ctx.object.query;
        let decode = |x: &[f64]| {
            let rotation = R0
                * Rotation::from_axis_angle(Vec3::Z, x[1])
                * Rotation::from_axis_angle(Vec3::X, x[2]);
            (
                Pose::from_parts(p + x[0] * n, rotation),
                ctx.gripper.approach_posture(&x[3..]),
            )
        };
        let energy = |x: &[f64], rejects: &dyn Fn(f64) -> bool| {
            let (X_OG, q) = decode(x);
            if in_collision(ctx.gripper, &X_OG, &q, object) {
                return None;
            }
            let g = ctx.gripper;
            let s = o.distance_scale;
            let e = contact_energy_unless(g, object, &X_OG, &q, &ctx.contacts, s, rejects)?;
            (!rejects(e)).then_some(e)
        };
        for j in 0..o.rolls.max(1) {
            let phi0 = j as f64 * 2.0 * PI / o.rolls.max(1) as f64;
            lo[1] = phi0 - o.delta_roll;
            hi[1] = phi0 + o.delta_roll;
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
            let Some((x, e)) = self.minimise(&energy, &start, &lo, &hi, &mut rng) else {
                continue;
            };
            if e > o.max_energy {
                continue;
            }
            // The search saw the planning model; the hand closes from the coupled posture
            // at the same α, the closing model of the underactuated fingers.
            let (X_OG, _) = decode(&x);
            let q = ctx.gripper.posture(&x[3..]);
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
}
