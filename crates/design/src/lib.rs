//! Modular gripper design after the modular-grasping paper's Algorithm 1: start from one
//! module and add identical 1-DoF modules, trying every finger configuration and base
//! layout, until a planner finds a grasp of the desired quality. This crate holds the
//! search: the bounds on modules per finger ([`bounds`]), the lazy enumeration of
//! configurations in the paper's order ([`enumerate`]), the grippers they describe
//! ([`modular`]: chains of modules on a base) and the loop with the paper's
//! approach-and-close planner ([`search`]).

pub mod bounds;
pub mod enumerate;
pub mod modular;
pub mod paper;
pub mod search;

pub use bounds::{modules_per_finger, modules_per_finger_max, modules_per_finger_min};
pub use enumerate::{Configuration, configurations, configurations_among, partitions};
pub use search::{
    ApproachRay, DesignOptions, DesignPlanner, DesignProgress, DesignResult, Trial, axis_rays,
    best_sampled_grasp, design, design_until, design_with_progress, gripper_of,
};
