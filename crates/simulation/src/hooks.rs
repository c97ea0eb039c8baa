//! The contact hook of a grasp world: belts drive their contacts' surface velocity, and
//! hand–object contacts get the torsional friction of their patch ([`crate::patch`]).

use crate::belts::Belt;
use crate::patch::{P2, spin_scale};
use graspkit_spatial::Vec3;
use rapier3d_f64::prelude::*;

pub(crate) struct ContactHooks<'a> {
    /// The object's collider: its contacts with the hand get the patch correction when the
    /// collider's hooks are on ([`crate::GraspWorld::set_patch_torsion`]).
    pub object: ColliderHandle,
    /// The belts, with the colliders carrying each and their speeds.
    pub belts: &'a [Belt],
}

impl PhysicsHooks for ContactHooks<'_> {
    fn modify_solver_contacts(&self, context: &mut ContactModificationContext) {
        let on_object = context.collider1 == self.object || context.collider2 == self.object;
        let object_hooked = context.colliders.get(self.object).is_some_and(|c| {
            c.active_hooks()
                .contains(ActiveHooks::MODIFY_SOLVER_CONTACTS)
        });
        let belt = self.belt_velocity(context);
        let Some(rigid) = context.rigid_mut() else {
            return;
        };
        if on_object && object_hooked {
            correct_spin(rigid.solver_contacts, *rigid.normal);
        }
        if let Some(v) = belt {
            for c in rigid.solver_contacts.iter_mut() {
                c.tangent_velocity = v;
            }
        }
    }
}

impl ContactHooks<'_> {
    /// The target tangential velocity of a belt contact (rapier's conveyor-belt
    /// mechanism), None when neither collider is a running belt.
    fn belt_velocity(&self, context: &mut ContactModificationContext) -> Option<Vec3> {
        let (belt, side) = self.belts.iter().find_map(|b| {
            if b.colliders.contains(&context.collider1) {
                Some((b, 1.0))
            } else if b.colliders.contains(&context.collider2) {
                Some((b, -1.0))
            } else {
                None
            }
        })?;
        if belt.speed == 0.0 {
            return None;
        }
        let drive_W = belt.drive_W(context.bodies.get(belt.body)?.position());
        let n = *context.rigid_mut()?.normal;
        // The belt's surface moves along its drive; tangent_velocity is the target of the
        // second body's surface velocity relative to the first's, so it takes the belt's
        // velocity with the sign of the belt's side.
        Some((drive_W - n * drive_W.dot(n)) * (belt.speed * side))
    }
}

/// Moves the contacts toward their mean in the tangent plane (both anchors alike, so the
/// separations along `normal` stay) by the factor that gives rapier's twist friction the
/// patch's mean lever arm.
fn correct_spin(contacts: &mut [SolverContact], normal: Vec3) {
    if contacts.len() < 2 {
        return;
    }
    let (t1, t2) = normal.any_orthonormal_pair();
    let mid = |c: &SolverContact| (c.anchor1 + c.anchor2) * 0.5;
    let n = contacts.len() as f64;
    let centre = contacts.iter().map(mid).sum::<Vec3>() / n;
    let planar: Vec<P2> = contacts
        .iter()
        .map(|c| {
            let r = mid(c) - centre;
            [r.dot(t1), r.dot(t2)]
        })
        .collect();
    let s = spin_scale(&planar);
    if s >= 1.0 {
        return;
    }
    for (c, p) in contacts.iter_mut().zip(&planar) {
        let shift = (t1 * p[0] + t2 * p[1]) * (s - 1.0);
        c.anchor1 += shift;
        c.anchor2 += shift;
    }
}
