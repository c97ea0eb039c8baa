//! Belts in the simulator: each active surface of the gripper is its own moving contact
//! surface with a signed commanded speed (m/s), a motor that slows under load and stalls at
//! a set force, and an integrated travel (the belt's position, what an encoder reads).
//!
//! Why a motor model: BOP's belts (the thesis in `../shared/seeds/003_…`, §3.1.2) are
//! driven through 1030:1 worm gearboxes sized so that at a 40 N contact force the belts
//! slip on the object before the motor stalls, even at μ = 1. Below the stall force the
//! belt runs at `command · (1 − load / stall)` (a DC motor's linear torque–speed line);
//! at or above it, the non-backdrivable gearbox holds the belt still.

use graspkit_gripper::Gripper;
use graspkit_spatial::{Pose, Vec3};
use rapier3d_f64::prelude::*;

/// One belt: an active surface of the gripper in the running simulation.
#[derive(Clone, Debug)]
pub struct Belt {
    /// The active surface's name in the gripper.
    pub name: String,
    /// The link carrying it.
    pub link: usize,
    /// Commanded surface speed, m/s along the surface's drive direction.
    pub command: f64,
    /// Surface speed over the last step, m/s (the command slowed by the load).
    pub speed: f64,
    /// Friction force the object put on the belt against its motion last step, N.
    pub load: f64,
    /// Distance the belt surface has moved, m (signed, along the drive direction).
    pub travel: f64,
    pub(crate) body: RigidBodyHandle,
    pub(crate) colliders: Vec<ColliderHandle>,
    /// Drive direction in the link frame (unit).
    pub(crate) drive_L: Vec3,
}

impl Belt {
    /// The drive direction in W, given the link's pose.
    pub fn drive_W(&self, X_WL: &Pose) -> Vec3 {
        X_WL.rotation * self.drive_L
    }
}

/// The gripper's active surfaces as belts on their link bodies (no colliders yet).
pub(crate) fn belts_of(gripper: &Gripper, links: &[RigidBodyHandle]) -> Vec<Belt> {
    gripper
        .active_surfaces()
        .iter()
        .map(|a| Belt {
            name: a.name.clone(),
            link: a.link,
            command: 0.0,
            speed: 0.0,
            load: 0.0,
            travel: 0.0,
            body: links[a.link],
            colliders: Vec::new(),
            drive_L: a.drive_L.normalize_or(Vec3::ZERO),
        })
        .collect()
}

/// Which of `gripper`'s active surfaces on link `l` a collider centred at `p_L` (link
/// frame) carries: the one whose centre is nearest in the surface's plane. A link with
/// one collider per belt (BOP's two strips) gets one belt per collider; a link with one
/// collider and several surfaces drives only the nearest.
pub(crate) fn belt_of_collider(gripper: &Gripper, l: usize, p_L: Vec3) -> Option<usize> {
    gripper
        .active_surfaces()
        .iter()
        .enumerate()
        .filter(|(_, a)| a.link == l)
        .map(|(i, a)| {
            let d = p_L - a.p_L;
            let n = a.n_L.normalize_or(Vec3::ZERO);
            (i, (d - n * d.dot(n)).length())
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// Measures each belt's load from the contacts of the step just taken, integrates its
/// travel over `dt`, and sets its speed for the next step from its command and the load.
pub(crate) fn update_belts(
    belts: &mut [Belt],
    world: &PhysicsWorld,
    object_collider: ColliderHandle,
    stall_force: f64,
    dt: f64,
) {
    // rapier keeps a manifold's friction impulse of the last substep as a world vector.
    let substep = dt / world.integration_parameters.num_solver_iterations.max(1) as f64;
    for belt in belts.iter_mut() {
        belt.travel += belt.speed * dt;
        let Some(body) = world.bodies.get(belt.body) else {
            continue;
        };
        let drive_W = belt.drive_W(body.position());
        let mut along = 0.0;
        for &c in &belt.colliders {
            let Some(pair) = world.narrow_phase.contact_pair(c, object_collider) else {
                continue;
            };
            // The impulse on collider1's body: the belt's when it is collider1.
            let sign = if pair.collider1 == c { 1.0 } else { -1.0 };
            for m in pair.manifolds() {
                if let Some(p) = m.points.iter().find(|p| p.data.impulse > 0.0) {
                    along += sign * p.data.warmstart_tangent_world.dot(drive_W) / substep;
                }
            }
        }
        // The object resists the belt's motion with a force against its drive.
        belt.load = -along * belt.command.signum();
        let slow = (1.0 - belt.load.max(0.0) / stall_force.max(1e-9)).clamp(0.0, 1.0);
        belt.speed = belt.command * slow;
    }
}

/// Where each belt touches the object now: the mean of its contact points carrying a
/// force in the last step, in W (None for a belt not touching).
pub(crate) fn belt_contacts(
    belts: &[Belt],
    world: &PhysicsWorld,
    object_collider: ColliderHandle,
) -> Vec<Option<Vec3>> {
    belts
        .iter()
        .map(|belt| {
            let (mut sum, mut n) = (Vec3::ZERO, 0.0);
            for &c in &belt.colliders {
                let Some(pair) = world.narrow_phase.contact_pair(c, object_collider) else {
                    continue;
                };
                let Some(X_W1) = world.colliders.get(pair.collider1).map(|c| *c.position()) else {
                    continue;
                };
                for m in pair.manifolds() {
                    for p in m.points.iter().filter(|p| p.data.impulse > 0.0) {
                        sum += X_W1 * p.local_p1;
                        n += 1.0;
                    }
                }
            }
            (n > 0.0).then(|| sum / n)
        })
        .collect()
}
