//! Arm motion for grasping (the Velvet paper §III-B's online phase: the first grasp with
//! IK, no collision and a collision-free arm motion; the pipeline paper §4.2's approach and
//! lift checks):
//!
//! - [`model`]: the arm's links from URDF collision geometry (the Panda's meshes as convex
//!   hulls) or as documented capsules (UR5, UR10), the gripper at its joint values on the
//!   last link, and a held object.
//! - [`world`]: the arm among obstacles in the base frame B; self-collision by the
//!   adjacent-link rule; a box broad phase and parry's narrow phase.
//! - [`edge`]: straight joint segments checked finely enough that no body point moves more
//!   than a set distance between checks.
//! - [`plan`]: RRT-Connect (`graspkit-rrt`) in the joint box, shortcutting, re-checking.
//! - [`cartesian`]: straight-line tip motion by stepped IK.
//! - [`timing`]: rest-to-rest trapezoidal timing within joint velocity and acceleration
//!   limits.
//! - [`grasp`]: transit, approach and lift for one grasp, or the stage that fails.
//!
//! Units: metres, radians, seconds; poses `X_AB` (frame B in frame A).

pub mod cartesian;
pub mod edge;
pub mod grasp;
pub mod model;
pub mod plan;
pub mod scenes;
pub mod timing;
pub mod world;

pub use edge::{Resolution, SweepBound};
pub use grasp::{
    GraspMotion, GraspProblem, GraspQuery, MotionRejection, MotionSettings, Stage,
    plan_grasp_motion,
};
pub use model::{ArmModel, Body, BodyGroup};
pub use plan::{JointPath, PlanFailure, PlanSettings, plan_path, verify};
pub use timing::{TimedPath, TimedPoint, time_path};
pub use world::{
    Check, Hit, Obstacle, ObstacleShape, Scratch, World, box_obstacle, cylinder_obstacle,
};

/// An arm description that cannot be turned into collision bodies.
#[derive(Debug, thiserror::Error)]
pub enum MotionError {
    #[error("link '{link}': {message}")]
    Geometry { link: String, message: String },
    #[error("the {gripper} gripper has {want} joints; the posture gives {got} finite values")]
    Posture {
        gripper: String,
        want: usize,
        got: usize,
    },
}
