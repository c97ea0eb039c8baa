//! Gripper models and what they do to an object.
//!
//! - [`Gripper`] ([`model`]): links with collision shapes, revolute/prismatic/fixed joints
//!   with limits and mimic couplings, the grasp frame `X_EG`, eigengrasps and named virtual
//!   contact sets. [`Gripper::new`] validates a description (cycles, dangling mimics,
//!   inverted or non-finite limits, …).
//! - [`kinematics`]: link poses `X_EL` / `X_OL` from joint values; [`Gripper::posture`]
//!   from eigengrasp amplitudes.
//! - [`collision`]: links overlapping the object, minimum distance.
//! - [`close`](close::close): the auto-grasp — joints move along their closing velocities
//!   until their links touch.
//! - [`approach`](approach::approach): translate along +z of G until first contact.
//! - [`contacts`]: contacts on the object (point, inward normal, link) with clustering.
//! - [`grasp`]: pose, close, extract, score with the Ferrari–Canny epsilon.
//! - [`urdf`]: a gripper from a URDF and a YAML sidecar of grasp metadata; [`export`]: the
//!   reverse.
//! - [`modular`]: grippers generated from a description (chains of identical modules on a
//!   linear, circular or opposable base).
//! - [`builtin`]: grippers shipped with graspkit (`robotiq-2f85`, `panda-hand`).
//!
//! Frames: E is the mount (flange) frame and the root link's frame; G the grasp frame
//! (+z approach, +y closing); a grasp is `X_OG`, the gripper in the object frame O.

pub mod approach;
pub mod builtin;
pub mod close;
pub mod collision;
pub mod contacts;
pub mod error;
pub mod export;
pub mod grasp;
pub mod kinematics;
pub mod model;
pub mod modular;
pub mod urdf;
mod validate;

pub use contacts::{ContactOptions, GraspContact};
pub use error::GripperError;
pub use grasp::{
    GraspEvaluation, GraspGeometry, ObjectFrame, contacts_quality, evaluate_grasp, grasp_geometry,
    grasp_geometry_centred, quality_contacts,
};
pub use model::{
    ActiveSurface, Collision, ContactSet, Eigengrasps, Gripper, Joint, JointKind, JointSpring,
    Link, Mimic, VirtualContact,
};
