//! What the hand's contacts do to the object: the wrench they put on it and the normal
//! force of each touching link.

use crate::world::GraspWorld;
use graspkit_spatial::Vec3;

impl GraspWorld {
    /// The force (N) and the torque about `p_W` (N·m) the hand's contacts put on the
    /// object over the last step, in W: each point's normal impulse over the step and each
    /// manifold's friction impulse of the last substep (applied at its points' centroid).
    pub fn object_wrench(&self, p_W: Vec3) -> (Vec3, Vec3) {
        let dt = self.world.integration_parameters.dt;
        let substep = dt
            / self
                .world
                .integration_parameters
                .num_solver_iterations
                .max(1) as f64;
        let (mut force, mut torque) = (Vec3::ZERO, Vec3::ZERO);
        for pair in self
            .world
            .narrow_phase
            .contact_pairs_with(self.object_collider)
        {
            if self
                .support
                .is_some_and(|t| pair.collider1 == t || pair.collider2 == t)
            {
                continue;
            }
            // Impulses are those on collider1's body; the normal points from 1 to 2.
            let sign = if pair.collider1 == self.object_collider {
                1.0
            } else {
                -1.0
            };
            let Some(X_W1) = self
                .world
                .colliders
                .get(pair.collider1)
                .map(|c| *c.position())
            else {
                continue;
            };
            for m in pair.manifolds() {
                let active: Vec<_> = m.points.iter().filter(|p| p.data.impulse > 0.0).collect();
                let Some(first) = active.first() else {
                    continue;
                };
                let mut centroid = Vec3::ZERO;
                for p in &active {
                    let at = X_W1 * p.local_p1;
                    let f = -m.data.normal * (p.data.impulse / dt) * sign;
                    force += f;
                    torque += (at - p_W).cross(f);
                    centroid += at / active.len() as f64;
                }
                let friction = first.data.warmstart_tangent_world / substep * sign;
                force += friction;
                torque += (centroid - p_W).cross(friction);
            }
        }
        (force, torque)
    }

    /// The links touching the object now, with the normal force each pushes with (N).
    pub fn contacts(&self) -> Vec<(usize, f64)> {
        let dt = self.world.integration_parameters.dt;
        let mut out: Vec<(usize, f64)> = Vec::new();
        for pair in self
            .world
            .narrow_phase
            .contact_pairs_with(self.object_collider)
        {
            if !pair.has_any_active_contact() {
                continue;
            }
            let other = if pair.collider1 == self.object_collider {
                pair.collider2
            } else {
                pair.collider1
            };
            if Some(other) == self.support {
                continue;
            }
            let Some(c) = self.world.colliders.get(other) else {
                continue;
            };
            let link = c.user_data as usize;
            let force = pair.total_impulse_magnitude() / dt;
            match out.iter_mut().find(|(l, _)| *l == link) {
                Some(e) => e.1 += force,
                None => out.push((link, force)),
            }
        }
        out.sort_by_key(|e| e.0);
        out
    }
}
