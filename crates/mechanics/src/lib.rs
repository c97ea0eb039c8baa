//! Grasp mechanics: what a gripper posed at `X_OG` does to an object.
//!
//! - [`collision`]: links overlapping the object or obstacles, minimum distance.
//! - [`close`](close::close): the auto-grasp — joints move along their closing velocities
//!   until their links touch.
//! - [`approach`](approach::approach): translate along +z of G until first contact.
//! - [`contacts`]: contacts on the object (point, inward normal, link) with clustering.
//! - [`evaluate`]: pose, close, extract, score with the Ferrari–Canny epsilon.
//!
//! The gripper is a [`graspkit_gripper::Gripper`]; the object a
//! [`graspkit_geometry::MeshQuery`] in its frame O; SI units throughout.

pub mod approach;
pub mod close;
pub mod collision;
pub mod contacts;
pub mod evaluate;

pub use contacts::{ContactOptions, GraspContact};
pub use evaluate::{
    GraspEvaluation, GraspGeometry, ObjectFrame, contacts_quality, evaluate_grasp, grasp_geometry,
    grasp_geometry_centred, quality_contacts,
};
pub use graspkit_quality::QualityModel;
