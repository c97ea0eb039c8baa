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
