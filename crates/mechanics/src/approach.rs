//! Approach: translate the whole gripper along +z of its grasp frame (from the palm toward
//! the object) until its first contact, as the modular-grasping paper approaches along the
//! palm normal until the object is hit.

use crate::collision::cast_shape;
use graspkit_geometry::MeshQuery;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::model::Gripper;
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;

/// Where the approach stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct Approach {
    /// The gripper pose after the approach, `X_OG`.
    pub X_OG: Pose,
    /// Distance travelled along +z of G, metres.
    pub distance: f64,
    /// The link that touched first, if the object was reached within `max_distance`.
    pub touching: Option<usize>,
}

/// Clearance left between the first-touching link and the object, metres: a link in exact
/// contact counts as colliding, which would block the closing that follows.
pub const APPROACH_CLEARANCE: f64 = 5e-4;

/// Clearance of an approach that ends touching: inside the contact tolerance (0.1 mm), so
/// the link that hit — a palm, a base plate — is one of the grasp's contacts, as in the
/// modular-grasping paper's approach "until it hits the target object".
pub const TOUCHING_CLEARANCE: f64 = 5e-5;

/// Moves the gripper at `X_OG` with joints `q` along +z of G by up to `max_distance`
/// (metres), stopping [`APPROACH_CLEARANCE`] short of the first contact with the object.
pub fn approach(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
    max_distance: f64,
) -> Approach {
    approach_to(gripper, X_OG, q, object, max_distance, APPROACH_CLEARANCE)
}

/// [`approach`] stopping `clearance` (metres) short of the first contact.
pub fn approach_to(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
    max_distance: f64,
    clearance: f64,
) -> Approach {
    let v = X_OG.rotation * Vec3::Z;
    let poses = link_poses_in_object(gripper, X_OG, q);
    let mut best: Option<(f64, usize)> = None;
    for (l, link) in gripper.links().iter().enumerate() {
        for c in &link.collision {
            let limit = best.map_or(max_distance, |(b, _)| b);
            let X_OS = poses[l] * c.X_LS;
            let t = cast_shape(c, &X_OS, v, limit, object).map(|(t, _)| t);
            if let Some(t) = t
                && best.is_none_or(|(b, _)| t < b)
            {
                best = Some((t, l));
            }
        }
    }
    let distance = best.map_or(max_distance, |(t, _)| (t - clearance).max(0.0));
    let mut moved = *X_OG;
    moved.translation += v * distance;
    Approach {
        X_OG: moved,
        distance,
        touching: best.map(|(_, l)| l),
    }
}
