//! Grippers shipped with graspkit, by name.

mod barrett;
mod bop;
mod frog;
mod panda_hand;
mod robotiq_2f85;
mod velvet;

use crate::model::Gripper;

/// Names of the built-in grippers.
pub const NAMES: &[&str] = &[
    "robotiq-2f85",
    "panda-hand",
    "barrett",
    "velvet",
    "modular",
    "bop",
    "frog",
];

/// A built-in gripper by name.
pub fn builtin(name: &str) -> Option<Gripper> {
    match name {
        "robotiq-2f85" => Some(robotiq_2f85::robotiq_2f85()),
        "panda-hand" => Some(panda_hand::panda_hand()),
        "barrett" => Some(barrett::barrett()),
        "velvet" => Some(velvet::velvet()),
        "bop" => Some(bop::bop()),
        "frog" => Some(frog::frog()),
        // The default modular gripper: two opposing fingers of two Y1 modules each.
        "modular" => crate::modular::modular(&crate::modular::ModularDescription {
            base: crate::modular::BaseType::Opposable,
            fingers: vec![2, 2],
            module: crate::modular::ModuleSpec::Y1,
            twist: 0.0,
        })
        .ok(),
        _ => None,
    }
}
