//! Simulated annealing over eigengrasp amplitudes and the wrist pose (Ciocarlie and Allen's
//! EigenGrasp planner as in GraspIt!; the pipeline paper §3.2), with Ingber's very fast
//! simulated re-annealing schedule:
//!
//! - temperature T(k) = T0 · exp(−c · k^(1/D)), k counting from K0;
//! - neighbour: each variable moves by its maximum jump times
//!   y = sign(u − ½) · T · ((1 + 1/T)^|2u − 1| − 1), u ~ U(0, 1) (heavy-tailed: most moves
//!   are small, a few span the range); out-of-range values are drawn again, circular
//!   variables (angles) wrap;
//! - Metropolis acceptance: a worse state is taken when exp((E_cur − E_new)·ε / T) > U(0, 1),
//!   ε the error scaling;
//! - the energy is the contact energy of [`crate::energy`]; states in collision are
//!   rejected outright.
//!
//! The state is the b eigengrasp amplitudes, then the grasp frame's position in O and its
//! orientation as Z-Y-X Euler angles (yaw, pitch, roll), all three treated as circular
//! (the double cover of SO(3) this gives is harmless to a stochastic search). The lowest
//! energy collision-free states seen are kept in a best list that suppresses near
//! duplicates; each is closed (auto-grasp) and scored with epsilon.

use crate::energy::{DEFAULT_DISTANCE_SCALE, contact_energy_unless};
use crate::relevance::RelevanceOptions;
use crate::{PlanContext, Planner, RestartOutcome, restart_rng};
use graspkit_geometry::SurfaceSampler;
use graspkit_mechanics::collision::in_collision;
use graspkit_spatial::{EulerRot, Vec3};
use graspkit_spatial::{Pose, Rotation};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Annealing parameters. [`AnnealingOptions::graspit`] are GraspIt!'s defaults;
/// [`Default`] is graspkit's tuned preset (see `docs/benchmarks.md` for the comparison).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnnealingOptions {
    /// Steps per restart.
    pub steps: u64,
    /// Schedule steps the run spans: step i of `steps` uses the temperature of schedule
    /// step K0 + i · span / steps, so a short run still cools over GraspIt!'s whole range
    /// (span = steps is GraspIt!'s own schedule).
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
    /// Multiplies every variable's maximum jump.
    pub neighbour_adjust: f64,
    /// Error scaling ε: energies are multiplied by it before the Metropolis test.
    pub error_adjust: f64,
    /// Size of the best list.
    pub best_list: usize,
    /// The energy's distance scale s, metres.
    pub distance_scale: f64,
    /// Best-list states closer than this are duplicates (position, metres; angle, radians).
    pub duplicate_distance: f64,
    pub duplicate_angle: f64,
}

impl AnnealingOptions {
    /// Most steps per restart a request may ask for (GraspIt! uses 70,000).
    pub const MAX_STEPS: u64 = 10_000_000;

    /// `Err` naming the first option out of its range.
    pub fn check(&self) -> Result<(), crate::PlannerError> {
        use crate::bounds::{count, positive, within};
        count("steps", self.steps, 1, Self::MAX_STEPS)?;
        count("schedule_span", self.schedule_span, 1, Self::MAX_STEPS)?;
        positive("t0", self.t0, 1e12)?;
        count("k0", self.k0, 0, u64::from(u32::MAX))?;
        within("neighbour_c", self.neighbour_c, 0.0, 1e3)?;
        within("error_c", self.error_c, 0.0, 1e3)?;
        positive("neighbour_dims", self.neighbour_dims, 1e3)?;
        positive("error_dims", self.error_dims, 1e3)?;
        positive("neighbour_adjust", self.neighbour_adjust, 1e3)?;
        positive("error_adjust", self.error_adjust, 1e12)?;
        count("best_list", self.best_list as u64, 1, 10_000)?;
        positive("distance_scale", self.distance_scale, 10.0)?;
        within("duplicate_distance", self.duplicate_distance, 0.0, 10.0)?;
        within("duplicate_angle", self.duplicate_angle, 0.0, PI)
    }

    /// GraspIt!'s ANNEAL_DEFAULT schedule (T0 = 1e6, K0 = 30000, c = 7, D = 8, ε = 1e-6)
    /// with its 70,000 steps per planning run and a best list of 20.
    pub fn graspit() -> AnnealingOptions {
        AnnealingOptions {
            steps: 70_000,
            schedule_span: 70_000,
            t0: 1e6,
            k0: 30_000,
            neighbour_c: 7.0,
            neighbour_dims: 8.0,
            error_c: 7.0,
            error_dims: 8.0,
            neighbour_adjust: 1.0,
            error_adjust: 1e-6,
            best_list: 20,
            distance_scale: DEFAULT_DISTANCE_SCALE,
            duplicate_distance: 0.01,
            duplicate_angle: 20f64.to_radians(),
        }
    }

    fn temperature(&self, c: f64, dims: f64, k: u64) -> f64 {
        self.t0 * (-c * (k as f64).powf(1.0 / dims)).exp()
    }
}

impl Default for AnnealingOptions {
    /// GraspIt!'s schedule compressed into shorter runs: many short restarts find more
    /// distinct force-closure grasps in a fixed time than few long ones (measured, see
    /// `docs/benchmarks.md`).
    fn default() -> Self {
        AnnealingOptions {
            steps: 4_000,
            ..AnnealingOptions::graspit()
        }
    }
}

/// One search variable: range, largest jump, and whether it wraps.
#[derive(Clone, Copy, Debug)]
struct Variable {
    lo: f64,
    hi: f64,
    jump: f64,
    circular: bool,
}

/// The simulated-annealing planner.
pub struct Annealing {
    pub options: AnnealingOptions,
}

/// Largest distance from G's origin to a virtual contact at the open posture (metres): how
/// far from the object the grasp frame can be and still have contacts near it.
fn reach(ctx: &PlanContext) -> f64 {
    ctx.open_contacts_in_G()
        .iter()
        .map(|p| p.length())
        .fold(0.01, f64::max)
}

struct Search<'a> {
    ctx: &'a PlanContext<'a>,
    vars: Vec<Variable>,
    amplitudes: usize,
}

impl Search<'_> {
    fn new<'a>(ctx: &'a PlanContext<'a>) -> Search<'a> {
        let eg = &ctx.gripper.eigengrasps();
        let mut vars: Vec<Variable> = eg
            .bounds
            .iter()
            .map(|&(lo, hi)| Variable {
                lo,
                hi,
                jump: hi - lo,
                circular: false,
            })
            .collect();
        let amplitudes = vars.len();
        let half = ctx.object.bounding_radius + reach(ctx);
        let c = ctx.object.bounding_center;
        for k in 0..3 {
            vars.push(Variable {
                lo: c[k] - half,
                hi: c[k] + half,
                jump: half,
                circular: false,
            });
        }
        for _ in 0..3 {
            vars.push(Variable {
                lo: -PI,
                hi: PI,
                jump: PI,
                circular: true,
            });
        }
        Search {
            ctx,
            vars,
            amplitudes,
        }
    }

    fn decode(&self, x: &[f64]) -> (Pose, Vec<f64>) {
        let n = self.amplitudes;
        let q = self.ctx.gripper.posture(&x[..n]);
        let rotation = Rotation::from_euler(EulerRot::ZYX, x[n + 3], x[n + 4], x[n + 5]);
        (
            Pose::from_parts(Vec3::new(x[n], x[n + 1], x[n + 2]), rotation),
            q,
        )
    }

    /// Contact energy, or None in collision.
    fn energy(&self, x: &[f64], scale: f64) -> Option<f64> {
        self.energy_unless(x, scale, &|_| false)
    }

    /// Contact energy, or None in collision or when `rejects` (monotone) says yes to it or
    /// to a lower bound of it ([`contact_energy_unless`]). The collision check goes first:
    /// it is cheaper, and colliding states (pads inside the object) have low energies that
    /// the bound would not reject (measured: energy first made the paper's runs 10-40 %
    /// slower).
    fn energy_unless(&self, x: &[f64], scale: f64, rejects: &dyn Fn(f64) -> bool) -> Option<f64> {
        let (X_OG, q) = self.decode(x);
        let object = &self.ctx.object.query;
        if in_collision(self.ctx.gripper, &X_OG, &q, object) {
            return None;
        }
        let e = contact_energy_unless(
            self.ctx.gripper,
            object,
            &X_OG,
            &q,
            &self.ctx.contacts,
            scale,
            rejects,
        )?;
        (!rejects(e)).then_some(e)
    }

    /// A collision-free start: the grasp frame a reach away from a random surface point,
    /// facing it, at a random roll, with the mean posture.
    fn start(&self, rng: &mut ChaCha8Rng, scale: f64) -> Option<(Vec<f64>, f64)> {
        let sampler = SurfaceSampler::new(&self.ctx.object.mesh);
        let n = self.amplitudes;
        let d = reach(self.ctx);
        for _ in 0..200 {
            let s = sampler.sample(rng);
            let roll: f64 = rng.random::<f64>() * 2.0 * PI;
            if s.normal == Vec3::ZERO {
                continue;
            }
            let z = -s.normal;
            let rotation =
                Rotation::from_rotation_arc(Vec3::Z, z) * Rotation::from_axis_angle(Vec3::Z, roll);
            let (yaw, pitch, r) = rotation.to_euler(EulerRot::ZYX);
            let p = s.point + d * s.normal;
            let mut x = vec![0.0; n];
            x.extend([p.x, p.y, p.z, yaw, pitch, r]);
            for (v, var) in x.iter_mut().zip(&self.vars) {
                *v = v.clamp(var.lo, var.hi);
            }
            if let Some(e) = self.energy(&x, scale) {
                return Some((x, e));
            }
        }
        None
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

/// The lowest-energy distinct states seen, ascending.
struct BestList {
    states: Vec<(f64, Vec<f64>, Pose)>,
    capacity: usize,
    same: RelevanceOptions,
}

impl BestList {
    fn offer(&mut self, e: f64, x: &[f64], pose: Pose) {
        if self.states.len() == self.capacity && e >= self.states[self.capacity - 1].0 {
            return;
        }
        if let Some(i) = self.states.iter().position(|s| self.same.same(&s.2, &pose)) {
            if e >= self.states[i].0 {
                return;
            }
            self.states.remove(i);
        }
        let at = self.states.partition_point(|s| s.0 <= e);
        self.states.insert(at, (e, x.to_vec(), pose));
        self.states.truncate(self.capacity);
    }
}

impl Planner for Annealing {
    fn name(&self) -> &'static str {
        "sa"
    }

    fn restart(&self, ctx: &PlanContext, seed: u64, restart: u64) -> RestartOutcome {
        let o = &self.options;
        let mut out = RestartOutcome::default();
        let search = Search::new(ctx);
        let mut rng = restart_rng(seed, restart);
        let Some((mut x, mut e)) = search.start(&mut rng, o.distance_scale) else {
            return out;
        };
        let mut best = BestList {
            states: Vec::new(),
            capacity: o.best_list.max(1),
            same: RelevanceOptions {
                distance: o.duplicate_distance,
                angle: o.duplicate_angle,
                half_turn_symmetric: false,
            },
        };
        best.offer(e, &x, search.decode(&x).0);
        let mut y = x.clone();
        for step in 0..o.steps {
            let k = o.k0 + (step as u128 * o.schedule_span as u128 / o.steps as u128) as u64;
            let t_move = o.temperature(o.neighbour_c, o.neighbour_dims, k);
            let t_accept = o.temperature(o.error_c, o.error_dims, k);
            for ((yi, &xi), var) in y.iter_mut().zip(&x).zip(&search.vars) {
                let mut v = xi + var.jump * o.neighbour_adjust * ingber_step(&mut rng, t_move);
                if var.circular {
                    v = wrap(v, var.lo, var.hi);
                } else {
                    // Draw again a few times, then settle on the bound.
                    let mut tries = 0;
                    while !(var.lo..=var.hi).contains(&v) && tries < 8 {
                        v = xi + var.jump * o.neighbour_adjust * ingber_step(&mut rng, t_move);
                        tries += 1;
                    }
                    v = v.clamp(var.lo, var.hi);
                }
                *yi = v;
            }
            let u: f64 = rng.random();
            // Metropolis's test, monotone in e_new: the energy stops as soon as a lower
            // bound of it fails, with the same decisions as the full sum.
            let rejects =
                |e_new: f64| !(e_new < e || ((e - e_new) * o.error_adjust / t_accept).exp() > u);
            // Some: collision-free and accepted.
            if let Some(e_new) = search.energy_unless(&y, o.distance_scale, &rejects) {
                std::mem::swap(&mut x, &mut y);
                e = e_new;
                best.offer(e, &x, search.decode(&x).0);
            }
        }
        for (energy, state, X_OG) in &best.states {
            let (_, q) = search.decode(state);
            out.candidates += 1;
            if let Some(g) =
                ctx.close_and_score(X_OG, &q, Some(*energy), self.name(), seed, restart)
            {
                out.grasps.push(g);
            }
        }
        out
    }
}
