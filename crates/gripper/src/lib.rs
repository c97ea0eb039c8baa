//! Gripper models: what a hand is, read from and written to its files.
//!
//! - [`Gripper`] ([`model`]): links with collision shapes, revolute/prismatic/fixed joints
//!   with limits and mimic couplings, the grasp frame `X_EG`, eigengrasps, named virtual
//!   contact sets, belts and the default planner. [`Gripper::new`] validates a description
//!   (cycles, dangling mimics, inverted or non-finite limits, …).
//! - [`kinematics`]: link poses `X_EL` / `X_OL` from joint values; [`Gripper::posture`]
//!   from eigengrasp amplitudes.
//! - [`urdf`]: a gripper from a URDF and a YAML sidecar of grasp metadata; [`export`]: the
//!   reverse.
//! - [`builtin`]: grippers shipped with graspkit as embedded URDF + sidecar assets.
//!
//! What a posed gripper does to an object (collision, closing, contacts, evaluation) is in
//! `graspkit-mechanics`; the modular grippers the design search generates are in
//! `graspkit-design`.
//!
//! Frames: E is the mount (flange) frame and the root link's frame; G the grasp frame
//! (+z approach, +y closing); a grasp is `X_OG`, the gripper in the object frame O.

pub mod builtin;
pub mod error;
pub mod export;
pub mod kinematics;
pub mod model;
pub mod tendon;
pub mod urdf;
mod validate;

pub use error::GripperError;
pub use model::{
    ActiveSurface, ClosingMode, Collision, ContactSet, Eigengrasps, Gripper, Joint, JointKind,
    JointSpring, Link, Mimic, VirtualContact,
};
pub use tendon::{Backstop, RoutePoint, Tendon};
