//! Simulated annealing over eigengrasp amplitudes and the wrist pose (Ciocarlie and Allen's
//! EigenGrasp planner as in GraspIt!; the pipeline paper §3.2), with the schedule, neighbour
//! and Metropolis test of [`crate::optimize::anneal`]; the energy is the contact energy of
//! [`crate::energy`], and states in collision are rejected outright.
//!
//! The state is the b eigengrasp amplitudes, then the grasp frame's position in O and its
//! orientation as Z-Y-X Euler angles (yaw, pitch, roll), all three treated as circular
//! (the double cover of SO(3) this gives is harmless to a stochastic search). The lowest
//! energy collision-free states seen are kept in a best list that suppresses near
//! duplicates; each is closed (auto-grasp) and scored with epsilon.

use crate::energy::{DEFAULT_DISTANCE_SCALE, contact_energy_unless};
use crate::optimize::{Schedule, Variable, anneal};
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
    /// The schedule, spread over `steps` (its fields sit beside `steps` in a launch file:
    /// `planner.annealing.t0`).
    #[serde(flatten)]
    pub schedule: Schedule,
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
    pub const MAX_STEPS: u64 = Schedule::MAX_STEPS;

    /// `Err` naming the first option out of its range.
    pub fn check(&self) -> Result<(), crate::PlannerError> {
        use crate::bounds::{count, positive, within};
        count("steps", self.steps, 1, Self::MAX_STEPS)?;
        self.schedule.check()?;
        count("best_list", self.best_list as u64, 1, 10_000)?;
        positive("distance_scale", self.distance_scale, 10.0)?;
        within("duplicate_distance", self.duplicate_distance, 0.0, 10.0)?;
        within("duplicate_angle", self.duplicate_angle, 0.0, PI)
    }

    /// GraspIt!'s ANNEAL_DEFAULT schedule ([`Schedule::graspit`]) with its 70,000 steps per
    /// planning run and a best list of 20.
    pub fn graspit() -> AnnealingOptions {
        AnnealingOptions {
            steps: 70_000,
            schedule: Schedule::graspit(),
            best_list: 20,
            distance_scale: DEFAULT_DISTANCE_SCALE,
            duplicate_distance: 0.01,
            duplicate_angle: 20f64.to_radians(),
        }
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
            .map(|&(lo, hi)| Variable::bounded(lo, hi))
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
        let Some((x, e)) = search.start(&mut rng, o.distance_scale) else {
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
        let mut energy = |y: &[f64], rejects: &dyn Fn(f64) -> bool| {
            search.energy_unless(y, o.distance_scale, rejects)
        };
        let mut accepted = |x: &[f64], e: f64| best.offer(e, x, search.decode(x).0);
        anneal(
            &o.schedule,
            o.steps,
            &search.vars,
            (x, e),
            &mut rng,
            &mut energy,
            &mut accepted,
        );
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_schedule_reads_beside_steps_and_unknown_keys_are_refused() {
        let o: AnnealingOptions =
            serde_json::from_str(r#"{"steps": 5, "t0": 2.0, "k0": 7, "best_list": 3}"#).unwrap();
        assert_eq!(
            (o.steps, o.schedule.t0, o.schedule.k0, o.best_list),
            (5, 2.0, 7, 3)
        );
        assert_eq!(o.schedule.error_c, Schedule::graspit().error_c);
        let back = serde_json::to_value(o).unwrap();
        assert_eq!(back["t0"], 2.0);
        assert!(serde_json::from_str::<AnnealingOptions>(r#"{"t1": 2.0}"#).is_err());
    }
}
