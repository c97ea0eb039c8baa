//! graspkit: robot grasp analysis, synthesis, selection, design and physics validation.
//!
//! This crate is the one a Rust program (and the CLI, the HTTP service and the Python
//! bindings) uses: each use case is a function taking a typed request and returning a
//! typed, serializable report, with one [`Error`] whose [`ErrorKind`] says whether the
//! input was bad, something was missing or damaged, or something failed inside.
//!
//! | use case | function | request → report |
//! |---|---|---|
//! | inspect a mesh | [`mesh::mesh_info`] | [`mesh::MeshInfoRequest`] → [`mesh::MeshInfo`] |
//! | make a parametric object | [`mesh::make_mesh`] | [`mesh::ShapeSpec`] → [`mesh::MadeMesh`] |
//! | score contacts | [`quality::quality_of_file`] | a [`quality::ContactsFile`] → [`quality::QualityReport`] |
//! | resolve / describe / export a gripper | [`gripper::resolve_gripper`], [`gripper::GripperDescription::of`], [`gripper::export_gripper`] | [`gripper::GripperRef`] |
//! | evaluate a grasp pose | [`grasp::evaluate_pose`] | [`grasp::EvalRequest`] → [`grasp::EvalReport`] |
//! | plan grasps (and validate them) | [`plan::plan`] | [`plan::PlanRequest`] → [`plan::PlanOutcome`] |
//! | the grasp database | [`db::import_file`], [`db::export_grasps`], [`db::list_objects`], [`db::review_grasps`] | |
//! | select a stored grasp | [`select::SelectionService::select`] | [`select::SelectRequest`] → [`select::SelectionReport`] |
//! | design a modular gripper | [`design::design`] | [`design::DesignRequest`] → [`design::DesignReport`] |
//! | lift-test grasps | [`simulate::lift`] | [`simulate::LiftRequest`] → [`simulate::LiftReport`] |
//! | belt pull-in | [`simulate::pull_in`] | [`simulate::PullInRequest`] → [`simulate::PullInReport`] |
//! | FROG flexure data and fit | [`frog::flexure_data`], [`frog::flexure_fit`] | [`frog::FlexureDataRequest`] → [`frog::TorqueRecord`]; [`frog::FlexureFitRequest`] → [`frog::FlexureFitReport`] |
//! | look at and review grasps | [`view::Viewer`] | [`view::ViewerOptions`] → [`view::ViewerInfo`], [`view::ObjectGrasps`], [`view::GripperView`], [`view::ReviewChange`], [`view::ReplayView`] |
//!
//! Parallel use cases (plan, design, lift) run on the caller's rayon pool: install one
//! with `rayon::ThreadPoolBuilder` to choose the thread count; results do not depend on it.
//!
//! Units are SI; poses are monogram-named (`X_OG`: grasp frame G in object frame O) and
//! written `{position: {x, y, z}, orientation: {x, y, z, w}}` ([`PoseJson`]).
//!
//! ```
//! use graspkit::mesh::{ShapeSpec, shape_mesh};
//! let ball = shape_mesh(&ShapeSpec::Sphere { radius: 0.03, segments: 32, rings: 16 }).unwrap();
//! assert_eq!(ball.triangles().len(), 2 * 32 * 15);
//! let bad = shape_mesh(&ShapeSpec::Sphere { radius: -1.0, segments: 32, rings: 16 });
//! assert_eq!(bad.unwrap_err().kind(), graspkit::ErrorKind::BadInput);
//! ```

pub mod access;
pub mod db;
pub mod design;
pub mod error;
pub mod frog;
pub mod grasp;
mod grasp_cache;
pub mod gripper;
pub mod inhand;
pub mod mesh;
pub mod object;
pub mod plan;
pub mod plan_request;
pub mod planners;
pub mod quality;
pub mod select;
pub mod simulate;
pub mod text;
pub mod trajectory;
pub mod validate;
pub mod view;

pub use error::{Error, ErrorKind, Result};
pub use graspkit_files::{max_bytes as max_file_bytes, set_max_bytes as set_max_file_bytes};
pub use gripper::GripperRef;
pub use planners::PlannerName;

// The vocabulary of the requests and reports.
pub use graspkit_database::{ObjectProperties, Review};
pub use graspkit_geometry::Mesh;
pub use graspkit_grasp_file::{GraspFile, GraspRecord, Syntax};
pub use graspkit_gripper::{ClosingMode, Gripper};
pub use graspkit_planner::{Progress, Rank};
pub use graspkit_spatial::{Pose, PoseJson, QuatXyzw, Vec3, Xyz, pose_from_matrix, pose_to_matrix};
