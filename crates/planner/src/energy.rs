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

/// E for the gripper at `X_OG` with joints `q` and the virtual contacts `contacts`.
pub fn contact_energy(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q: &[f64],
    contacts: &[VirtualContact],
    distance_scale: f64,
) -> f64 {
    let poses = link_poses_in_object(gripper, X_OG, q);
    contacts
        .iter()
        .map(|c| {
            let X_OL = &poses[c.link];
            let p = *X_OL * c.p_L;
            let n = X_OL.rotation * c.n_L;
            let cp = object.closest_point(p);
            let cos = if cp.distance > ON_SURFACE {
                n.dot(cp.point - p) / cp.distance
            } else {
                -n.dot(cp.normal)
            };
            1.0 - cos + cp.distance / distance_scale
        })
        .sum()
}
