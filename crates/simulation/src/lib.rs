//! Physics validation of grasps on rapier3d-f64.
//!
//! - [`object`]: the object as a dynamic body: a convex hull (simplified to a few hundred
//!   support points) and mass properties from the mesh;
//! - [`world`]: the gripper's links as bodies joined at their URDF joints, driven by
//!   force-capped motors; the palm follows a commanded wrist trajectory;
//! - [`lift`]: the lift test (close, gravity on, lift, shake, hold) and its verdict;
//! - [`start`]: where a test may start (hand clear of the object and of the table);
//! - [`pull_in`]: belts pull a fingertip grasp into an enveloping one (Velvet Fingers
//!   §III-A), with the pull-out force before and after;
//! - [`patch`]: the torsional friction of a contact patch, which rapier's contact points
//!   over-estimate;
//! - [`record`]: trajectories for a viewer.
//!
//! Frames: W is the object's mesh frame O at the start, gravity along −z of W; grasp poses
//! are `X_OG` as everywhere in graspkit. SI units.

pub mod belts;
mod build;
pub mod cable_close;
mod contacts;
mod drive;
mod face_clip;
mod face_contacts;
pub mod holding;
mod hooks;
pub mod lift;
pub mod object;
pub mod patch;
pub mod pull_in;
pub mod record;
pub mod start;
pub mod tendon;
pub mod viscoelastic;
pub mod world;

pub use belts::Belt;
pub use lift::{Failure, LiftOptions, LiftOutcome, LiftProfile, Shake, lift_test, lift_tests};
pub use object::SimObject;
pub use pull_in::{PullInOptions, PullInOutcome, pull_in};
pub use world::{GraspWorld, JointDrive, SimSettings};

/// What can go wrong setting up a simulation.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("{0}")]
    Input(String),
}
