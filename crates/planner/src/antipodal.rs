//! The antipodal sampler for parallel jaws (the BOP chapter's Algorithm 1; Dex-Net's
//! sampler): pick a surface point p1 with outward normal n1, cast a ray along −n1 through
//! the object to where it leaves at p2 (normal n2), and grasp across the segment. The grasp
//! frame's origin sits at the midpoint, shifted along the approach axis by a sampled depth;
//! its closing axis y lies along p1→p2 and the approach axis z is rolled about it by a
//! sampled angle. A pair is kept only if both contact normals lie inside their friction
//! cones (angle to the contact line ≤ atan μ), it fits the open jaws, and the open
//! gripper does not collide; the jaws are then closed and the grasp scored.

use crate::{PlanContext, Planner, RestartOutcome, restart_rng};
use graspkit_geometry::SurfaceSampler;
use graspkit_mechanics::collision::in_collision;
use graspkit_spatial::{Mat3, Vec3};
use graspkit_spatial::{Pose, Rotation};
use rand::Rng;
use std::f64::consts::TAU;

/// Settings of the antipodal sampler.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AntipodalOptions {
    /// Surface points tried per restart.
    pub samples_per_restart: usize,
    /// Largest shift of the grasp frame along its approach axis from the contact midpoint,
    /// metres; None: half the spread of the gripper's virtual contacts along z of G (so the
    /// object stays between the pads).
    pub depth: Option<f64>,
    /// Width left free on each side when checking that the pair fits the open jaws, metres.
    pub clearance: f64,
}

impl AntipodalOptions {
    /// `Err` naming the first option out of its range.
    pub fn check(&self) -> Result<(), crate::PlannerError> {
        use crate::bounds::{count, within};
        count(
            "samples_per_restart",
            self.samples_per_restart as u64,
            1,
            1_000_000,
        )?;
        if let Some(d) = self.depth {
            within("depth", d, 0.0, 1.0)?;
        }
        within("clearance", self.clearance, 0.0, 1.0)
    }
}

impl Default for AntipodalOptions {
    fn default() -> Self {
        AntipodalOptions {
            samples_per_restart: 32,
            depth: None,
            clearance: 0.002,
        }
    }
}

/// The antipodal planner. Only for parallel jaws ([`graspkit_gripper::Gripper::jaw_opening`]).
pub struct Antipodal {
    pub options: AntipodalOptions,
}

/// Half the spread of the virtual contacts along z of G at the open posture (metres).
fn contact_depth(ctx: &PlanContext) -> f64 {
    let zs: Vec<f64> = ctx.open_contacts_in_G().iter().map(|p| p.z).collect();
    let lo = zs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = zs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if hi > lo { 0.5 * (hi - lo) } else { 0.005 }
}

impl Planner for Antipodal {
    fn name(&self) -> &'static str {
        "antipodal"
    }

    fn restart(&self, ctx: &PlanContext, seed: u64, restart: u64) -> RestartOutcome {
        let mut out = RestartOutcome::default();
        let Some(max_open) = ctx.gripper.max_jaw_opening() else {
            return out;
        };
        let mut rng = restart_rng(seed, restart);
        let sampler = SurfaceSampler::new(&ctx.object.mesh);
        let depth = self.options.depth.unwrap_or_else(|| contact_depth(ctx));
        let cos_cone = ctx.frame.model.mu.atan().cos();
        let q_open = ctx.gripper.open_posture();
        let max_width = max_open - 2.0 * self.options.clearance;
        for _ in 0..self.options.samples_per_restart {
            let s1 = sampler.sample(&mut rng);
            // Draw the roll and depth for every sample, kept or not, so each sample uses
            // the same amount of the random stream.
            let roll: f64 = rng.random::<f64>() * TAU;
            let shift: f64 = (2.0 * rng.random::<f64>() - 1.0) * depth;
            if s1.normal == Vec3::ZERO {
                continue;
            }
            let dir = -s1.normal;
            // The far side: the first crossing where the ray leaves the object.
            let Some(exit) = ctx
                .object
                .query
                .ray_hits(s1.point, dir, max_width)
                .into_iter()
                .find(|h| h.t > 1e-7)
            else {
                continue;
            };
            if exit.normal.dot(dir) <= 0.0 {
                // Entered again: an open (scanned) mesh, the ray left through a hole.
                continue;
            }
            let width = exit.t;
            if width < 1e-4 {
                continue;
            }
            let u = dir; // p1 → p2, unit
            // Contact 1 pushes along u (its inward normal is −n1 = u: inside its cone);
            // contact 2 pushes along −u against its inward normal −n2.
            if exit.normal.dot(u) < cos_cone {
                continue;
            }
            let (a, b) = u.any_orthonormal_pair();
            let z = roll.cos() * a + roll.sin() * b;
            let x = u.cross(z);
            let rotation = Rotation::from_mat3(&Mat3::from_cols(x, u, z));
            let mid = s1.point + 0.5 * width * u;
            let X_OG = Pose::from_parts(mid + shift * z, rotation);
            if in_collision(ctx.gripper, &X_OG, &q_open, &ctx.object.query) {
                continue;
            }
            out.candidates += 1;
            if let Some(g) = ctx.close_and_score(&X_OG, &q_open, None, self.name(), seed, restart) {
                out.grasps.push(g);
            }
        }
        out
    }
}
