//! A tendon's cable in the simulator (FROG, thesis §4.1.1–4.1.2): the spool's position
//! and the cable's tension are the actuator's only state, as on the real gripper.
//!
//! Each step the cable's path runs straight between its route points on the links (W);
//! its length `L(q)` gives the excursion `e = L(q0) − L(q)` the hand has taken in. The
//! spool winds in at its commanded speed; the cable between spool and hand is a spring
//! (`k_cable`), so the spool tension is `k_cable (p − e)`, capped by the motor's limit
//! f(p) at cable position `p` (the spool slips back rather than pull harder). The bowden
//! tube between them is a capstan: the hand's tension stays within
//! `[f e^(−μθ), f e^(μθ)]` of the spool's, at its lower end while the cable is pulled
//! in, its upper end while the flexures pull it out, and where it was while nothing slides.
//! The hand's tension acts at every route point along both runs meeting there: the joint
//! torques come from the route's geometry (`τ_j = f ∂L/∂q_j`), not from a table.

use crate::world::GraspWorld;
use graspkit_gripper::Tendon;
use graspkit_spatial::Vec3;
use rapier3d_f64::prelude::*;

/// Stiffness of the cable between spool and hand, N/m: far softer than a real braided
/// line (≈ 40 kN/m for 0.6 m of 0.5 mm Dyneema) because the force is applied explicitly:
/// on FROG at 1/600 s, 800 N/m already chattered slack against the light distal links
/// (their coupled mode near 1,400 rad/s, past the 2/Δt an explicit force integrates).
/// What this costs: the largest stiffness a close shows is the cable's (docs/frog.md).
pub const CABLE_STIFFNESS: f64 = 400.0;
/// Damping of that run, N·s/m (about 0.6 of critical for that mode): so a taut cable does
/// not bounce the fingers slack; at 1 N·s/m the explicit damping itself went unstable.
pub const CABLE_DAMPING: f64 = 0.5;

/// Cable speed (m/s) below which the bowden tube's friction is static: 3 % of FROG's
/// spool speed. Why not less: a spool held at its current limit follows the fingers'
/// solver jitter (µm per step), and a threshold below that flips the tube's friction
/// between its two directions every few steps, a limit cycle of the hand's tension.
const SLIDING: f64 = 1.0e-3;
/// Time constant of the low-pass filter on the cable's speed for that test, s.
const SLIDING_FILTER: f64 = 0.02;

/// The cable's state and its actuator.
#[derive(Clone, Debug)]
pub struct CableDrive {
    /// Route points: (link index, point in the link frame).
    route: Vec<(usize, Vec3)>,
    efficiency: f64,
    /// The path's length at the start, m.
    length0: f64,
    /// Cable wound in at the spool, m (the cable position p).
    pub position: f64,
    /// Spool speed, m/s of cable (spool angular speed × radius).
    pub speed: f64,
    /// Tension at the spool, N (what the motor's current measures).
    pub tension: f64,
    /// Tension at the hand, past the bowden tube, N.
    pub hand_tension: f64,
    /// Excursion the hand has taken in, m.
    pub excursion: f64,
    pub stiffness: f64,
    pub damping: f64,
    /// The cable's speed through the tube, low-passed, m/s.
    sliding: f64,
}

impl CableDrive {
    /// The cable of `tendon` on the hand of `world` as it stands, slack, spool at 0.
    pub fn new(tendon: &Tendon, world: &GraspWorld) -> CableDrive {
        let route: Vec<(usize, Vec3)> = tendon.route.iter().map(|r| (r.link, r.p_L)).collect();
        let length0 = path_length(&points_W(&route, world));
        CableDrive {
            route,
            efficiency: tendon.closing_efficiency(),
            length0,
            position: 0.0,
            speed: 0.0,
            tension: 0.0,
            hand_tension: 0.0,
            excursion: 0.0,
            stiffness: CABLE_STIFFNESS,
            damping: CABLE_DAMPING,
            sliding: 0.0,
        }
    }

    /// Advances the spool by one step of `dt` s with the tension capped at `limit` N,
    /// updates the tensions from the hand's pose in `world`, and returns the forces of the
    /// hand's tension on the link bodies (apply them with [`CableDrive::apply`] before the
    /// physics step).
    pub fn advance(&mut self, world: &GraspWorld, dt: f64, limit: f64) -> Vec<CableForce> {
        let p = points_W(&self.route, world);
        let excursion = self.length0 - path_length(&p);
        let rate = (excursion - self.excursion) / dt;
        self.excursion = excursion;
        let before = self.position;
        self.position += self.speed * dt;
        let stretch = self.position - excursion;
        let mut tension = if stretch > 0.0 {
            (self.stiffness * stretch + self.damping * (self.speed - rate)).max(0.0)
        } else {
            0.0
        };
        let limit = limit.max(0.0);
        if tension > limit {
            // The motor is at its current limit: the cable pulls the spool back (never
            // ahead of where it was wound to).
            tension = limit;
            self.position = self.position.min(excursion + limit / self.stiffness);
        }
        self.tension = tension;
        let (low, high) = (tension * self.efficiency, tension / self.efficiency);
        // The tube's friction opposes the cable's sliding: kinetic while the spool winds in
        // or pays out, static (anywhere in the band) while it stands.
        let a = dt / (SLIDING_FILTER + dt);
        self.sliding += a * ((self.position - before) / dt - self.sliding);
        let v = self.sliding;
        self.hand_tension = if v > SLIDING {
            low
        } else if v < -SLIDING {
            high
        } else {
            self.hand_tension.clamp(low, high)
        };
        self.forces(world, &p)
    }

    /// The forces of the hand's tension at the route points `p` (W). The anchor pulls
    /// along its one run; the exit (on the mount) carries none.
    fn forces(&self, world: &GraspWorld, p: &[Vec3]) -> Vec<CableForce> {
        let f = self.hand_tension;
        let mut out = Vec::with_capacity(p.len());
        if f <= 0.0 {
            return out;
        }
        let toward = |a: Vec3, b: Vec3| (b - a).normalize_or_zero();
        for i in 0..p.len() - 1 {
            let mut pull = toward(p[i], p[i + 1]);
            if i > 0 {
                pull += toward(p[i], p[i - 1]);
            }
            if let Some(&body) = world.links.get(self.route[i].0) {
                out.push(CableForce {
                    body,
                    force: pull * f,
                    at: p[i],
                });
            }
        }
        out
    }

    /// Applies `forces` to their bodies (for [`GraspWorld::step_with`]).
    pub fn apply(forces: &[CableForce], physics: &mut PhysicsWorld) {
        for c in forces {
            if let Some(b) = physics.bodies.get_mut(c.body)
                && b.is_dynamic()
            {
                b.add_force_at_point(c.force, c.at, true);
            }
        }
    }
}

/// The cable's pull on one link's body: `force` (N) at `at` (m), both in W.
#[derive(Clone, Copy, Debug)]
pub struct CableForce {
    pub body: RigidBodyHandle,
    pub force: Vec3,
    pub at: Vec3,
}

/// The route points in W.
fn points_W(route: &[(usize, Vec3)], world: &GraspWorld) -> Vec<Vec3> {
    route
        .iter()
        .map(|&(l, p_L)| world.link_pose(l) * p_L)
        .collect()
}

fn path_length(p: &[Vec3]) -> f64 {
    p.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}
