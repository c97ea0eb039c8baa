//! Grippers shipped with graspkit, by name.

mod robotiq_2f85;

use crate::model::Gripper;

/// Names of the built-in grippers.
pub const NAMES: &[&str] = &["robotiq-2f85"];

/// A built-in gripper by name.
pub fn builtin(name: &str) -> Option<Gripper> {
    match name {
        "robotiq-2f85" => Some(robotiq_2f85::robotiq_2f85()),
        _ => None,
    }
}
