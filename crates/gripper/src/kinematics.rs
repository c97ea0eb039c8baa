//! Forward kinematics.

use crate::model::{Gripper, JointKind};
use graspkit_spatial::Pose;

/// Motion of a joint's child relative to the joint frame at value `q`.
pub fn joint_motion(kind: JointKind, axis: graspkit_spatial::Vec3, q: f64) -> Pose {
    kind.motion(axis, q)
}

/// Pose `X_EL` of every link in the mount frame E for joint values `q` (one per joint, in
/// [`Gripper::joints`] order; radians or metres).
pub fn link_poses(gripper: &Gripper, q: &[f64]) -> Vec<Pose> {
    let mut X_EL = vec![Pose::IDENTITY; gripper.links.len()];
    // Joints are sorted parent-first, so each parent pose is ready when needed.
    for (j, joint) in gripper.joints.iter().enumerate() {
        X_EL[joint.child] =
            X_EL[joint.parent] * joint.X_PJ * joint_motion(joint.kind, joint.axis, q[j]);
    }
    X_EL
}

/// Pose `X_OL` of every link in the object frame O, for the gripper at `X_OG`.
pub fn link_poses_in_object(gripper: &Gripper, X_OG: &Pose, q: &[f64]) -> Vec<Pose> {
    let X_OE = *X_OG * gripper.X_EG.inverse();
    link_poses(gripper, q)
        .into_iter()
        .map(|X_EL| X_OE * X_EL)
        .collect()
}
