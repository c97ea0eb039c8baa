//! The contact energy of a hand posture near an object (the pipeline paper's Eq. 14; the
//! Velvet Fingers paper's Eq. 1; GraspIt!'s contact energy):
//!
//! E = Σ_c (1 − n̂_c · o_c / ‖o_c‖ + ‖o_c‖ / s)
//!
//! over the gripper's virtual contacts c, where n̂_c is the contact's outward normal and
//! o_c the vector from the contact to its closest object point. A contact sitting on the
//! surface and facing it costs 0; each metre of gap costs 1/s, and facing away costs up
//! to 2.

use graspkit_geometry::MeshQuery;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::{Gripper, VirtualContact};
use graspkit_spatial::Pose;

/// Default distance scale s (metres): 20 mm of gap costs as much as a contact normal 90°
/// off. GraspIt!'s contact energy (mean of mm distance + 50·(1 − cos)) amounts to 50 mm;
/// 5, 10, 20, 30 and 50 mm were measured with the SA planner (docs/benchmarks.md) and
/// 20 mm gave the most force-closure grasps: a weaker alignment term leaves pads tilted
/// so they touch at an edge, a weaker distance term leaves contacts hovering.
pub const DEFAULT_DISTANCE_SCALE: f64 = 0.02;

/// Gaps under this (metres) take the direction from the object's surface normal, as the
/// vector to the closest point has no direction left.
const ON_SURFACE: f64 = 1e-9;

/// How far below 0 one contact's term can fall by rounding (|cos| ≤ 1 + a few ulps).
const TERM_ROUNDING: f64 = 1e-9;

/// E for the gripper at `X_OG` with joints `q` and the virtual contacts `contacts`.
pub fn contact_energy(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q: &[f64],
    contacts: &[VirtualContact],
    distance_scale: f64,
) -> f64 {
    contact_energy_unless(gripper, object, X_OG, q, contacts, distance_scale, &|_| {
        false
    })
    .expect("never stopped")
}

/// [`contact_energy`], stopped early: after each contact, `rejects(lower)` is asked with a
/// lower bound of E (the sum so far; every later term is ≥ 0 up to rounding); once it
/// says yes, None. The caller's `rejects` must be monotone (true for `lower` implies true
/// for anything larger), so None means it would reject E itself. When it never says yes,
/// the value is bit for bit [`contact_energy`]'s (the same terms summed in the same
/// order). Simulated annealing rejects most moves late in a run; this skips their
/// remaining closest-point queries, the bulk of a step's cost.
pub fn contact_energy_unless(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q: &[f64],
    contacts: &[VirtualContact],
    distance_scale: f64,
    rejects: &dyn Fn(f64) -> bool,
) -> Option<f64> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    // -0.0, as `Iterator::sum` starts, so the result matches a plain sum to the bit.
    let mut sum = -0.0;
    for (k, c) in contacts.iter().enumerate() {
        let X_OL = &poses[c.link];
        let p = *X_OL * c.p_L;
        let n = X_OL.rotation * c.n_L;
        let cp = object.closest_point(p);
        let cos = if cp.distance > ON_SURFACE {
            n.dot(cp.point - p) / cp.distance
        } else {
            -n.dot(cp.normal)
        };
        sum += 1.0 - cos + cp.distance / distance_scale;
        let left = (contacts.len() - k - 1) as f64;
        if k + 1 < contacts.len() && rejects(sum - left * TERM_ROUNDING) {
            return None;
        }
    }
    Some(sum)
}
