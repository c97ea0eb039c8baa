//! Where a lift test may start: the open hand clear of the object (or of its finer
//! collision shape) and, in a pick from a surface, of the table.

use crate::object::SimObject;
use crate::world::GraspWorld;
use graspkit_gripper::Gripper;
use graspkit_spatial::Pose;

/// How deep the hand at `X_OG` with joints `q` overlaps the object's collision shape.
pub fn start_penetration(gripper: &Gripper, object: &SimObject, X_OG: &Pose, q: &[f64]) -> f64 {
    let poses = graspkit_gripper::kinematics::link_poses_in_object(gripper, X_OG, q);
    let mut depth: f64 = 0.0;
    for (l, link) in gripper.links().iter().enumerate() {
        for c in &link.collision {
            let X_OS = poses[l] * c.X_LS;
            if let Ok(Some(contact)) = parry3d_f64::query::contact(
                &Pose::IDENTITY,
                object.shape.as_ref(),
                &X_OS,
                c.shape.as_ref(),
                0.0,
            ) {
                depth = depth.max(-contact.dist);
            }
        }
    }
    depth
}

/// How deep the hand at `X_OG` with joints `q` starts inside a table whose top is at
/// height `top` of O (metres).
pub fn support_penetration(gripper: &Gripper, X_OG: &Pose, q: &[f64], top: f64) -> f64 {
    let poses = graspkit_gripper::kinematics::link_poses_in_object(gripper, X_OG, q);
    let (X_OT, table) = (GraspWorld::support_pose(top), GraspWorld::support_shape());
    let mut depth: f64 = 0.0;
    for (l, link) in gripper.links().iter().enumerate() {
        for c in &link.collision {
            let X_OS = poses[l] * c.X_LS;
            if let Ok(Some(contact)) =
                parry3d_f64::query::contact(&X_OT, table.as_ref(), &X_OS, c.shape.as_ref(), 0.0)
            {
                depth = depth.max(-contact.dist);
            }
        }
    }
    depth
}

/// The height of the object's lowest point in O (where a table under it has its top).
pub fn resting_height(object: &SimObject) -> f64 {
    object.shape.compute_local_aabb().mins.z
}

/// The collision shape to simulate from the open hand at `X_OG`: `object`'s own when the
/// hand overlaps it by at most `max_depth`, else its fallback if that one is clear; Err
/// with the smallest overlap otherwise.
pub fn clear_start<'a>(
    gripper: &Gripper,
    object: &'a SimObject,
    X_OG: &Pose,
    q: &[f64],
    max_depth: f64,
) -> Result<&'a SimObject, f64> {
    let depth = start_penetration(gripper, object, X_OG, q);
    if depth <= max_depth {
        return Ok(object);
    }
    match &object.fallback {
        Some(finer) => {
            let d = start_penetration(gripper, finer, X_OG, q);
            if d <= max_depth {
                Ok(finer)
            } else {
                Err(d.min(depth))
            }
        }
        None => Err(depth),
    }
}
