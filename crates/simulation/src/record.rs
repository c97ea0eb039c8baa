//! Trajectories for a viewer: the object's and every link's pose in W over time.

use graspkit_spatial::PoseJson;
use serde::{Deserialize, Serialize};

/// One recorded instant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Seconds since the start.
    pub t: f64,
    /// `X_WO`.
    pub object: PoseJson,
    /// `X_WL` of every link, in the gripper's link order.
    pub links: Vec<PoseJson>,
}

/// A recorded run (format `graspkit.trajectory/1` when written by the CLI).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// Seconds between frames.
    pub dt: f64,
    /// Link names, in the order of [`Frame::links`].
    pub links: Vec<String>,
    pub frames: Vec<Frame>,
}

impl Trajectory {
    /// Binary glTF of the run: the object (its mesh, `object` in O) and every link (its
    /// collision shapes) as nodes moving along the recorded poses, in W.
    pub fn to_glb(
        &self,
        gripper: &graspkit_gripper::Gripper,
        object: &graspkit_geometry::Mesh,
    ) -> Vec<u8> {
        use graspkit_scene::{Animation, GraspScene, link_part, object_part};
        let mut parts = vec![object_part(object)];
        parts.extend((0..gripper.links().len()).map(|l| link_part(gripper, l)));
        let pose = |p: &PoseJson| {
            graspkit_spatial::Pose::from_parts(
                p.position.into(),
                graspkit_spatial::Quat::from_xyzw(
                    p.orientation.x,
                    p.orientation.y,
                    p.orientation.z,
                    p.orientation.w,
                ),
            )
        };
        let mut poses: Vec<Vec<graspkit_spatial::Pose>> = vec![Vec::new(); parts.len()];
        for f in &self.frames {
            poses[0].push(pose(&f.object));
            for (l, p) in f.links.iter().enumerate().take(parts.len() - 1) {
                poses[l + 1].push(pose(p));
            }
        }
        let times: Vec<f64> = self.frames.iter().map(|f| f.t).collect();
        GraspScene { parts }.to_animated_glb(&Animation {
            times: &times,
            poses: &poses,
        })
    }
}
