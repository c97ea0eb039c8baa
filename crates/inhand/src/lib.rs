//! In-hand manipulation with belt fingers: BOP, the thesis in `../shared/seeds/003_…`,
//! chapter 3.
//!
//! A parallel jaw whose two fingers each carry two belts side by side moves a held
//! object without letting go by driving the four belts in patterns (§3.1.2). In graspkit's
//! grasp frame G (+z approach, +y closing, x completing the right-handed frame):
//!
//! | primitive | thesis name | belts | object twist in G |
//! |---|---|---|---|
//! | [`Primitive::Translate`] | Z-translation | all four the same way | v along z |
//! | [`Primitive::Pitch`] | pitch | one finger's belts against the other's | ω about x |
//! | [`Primitive::Roll`] | roll | each finger's two belts against each other, the same on both fingers in G (mirrored in the fingers' own frames) | ω about y |
//!
//! - [`primitive`]: the map between belt speeds and the object's twist, derived from
//!   where each belt touches the object and which way it drives ([`belt_speeds`],
//!   [`twist_of`]).
//! - [`estimate`]: the change of `X_GO` since a primitive began, as §3.1.3 estimates it
//!   (projected rays for the rotations, tracked through full turns; the z change with the
//!   rotations removed), and a motion-capture stand-in with noise and latency.
//! - [`control`]: open-loop (belt travel only) and closed-loop (proportional controllers
//!   on the estimate) execution of a primitive in the physics simulator.
//! - [`trials`]: the accuracy experiment's perturbed placements (§3.3.2).
//! - [`limits`]: the force and torques of the primitives on a clamped plate and
//!   cylinder (§3.3.1).
//! - [`model`]: the fast quasi-static primitive model (rigid hull between two belt planes).
//! - [`modes`]: an object's grasp modes — which smooth surface each finger touches —
//!   between which no primitive sequence leads (§3.2.3).
//! - [`plan`]: grasp-to-grasp RRT-Connect (Algorithms 1–2) on [`graspkit_rrt`].
//! - [`execute`]: a plan run step by step in physics with the closed-loop controllers.
//! - [`metric`]: the planner's distance between two grasps (10 cm ≡ π rad, §3.1.4).

pub mod control;
pub mod estimate;
pub mod execute;
pub mod limits;
pub mod metric;
pub mod model;
pub mod modes;
pub mod plan;
pub mod primitive;
mod replay;
pub mod trials;

pub use control::{ControlSettings, LoopKind, PrimitiveRun, run_primitive};
pub use estimate::{Change, Estimator, PoseSensor};
pub use metric::grasp_distance;
pub use primitive::{BeltContact, InHandTwist, Primitive, belt_speeds, twist_of};
pub use trials::{TrialSpec, perturbed_grasp, run_trial};
