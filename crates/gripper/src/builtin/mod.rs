//! Grippers shipped with graspkit, by name: URDF + grasp-metadata sidecar assets embedded
//! in the binary (`crates/gripper/assets/`), read through the same reader a user's gripper
//! file goes through. Each URDF's header describes its model, its sources and what was
//! assumed. `modular` is generated ([`crate::modular`]), not stored.

use crate::model::Gripper;
use crate::urdf::gripper_from_urdf;
use graspkit_geometry::{MeshError, MeshFormat, parse_mesh};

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

/// One embedded gripper description: its files' names and contents.
struct Asset {
    name: &'static str,
    urdf: (&'static str, &'static str),
    sidecar: (&'static str, &'static str),
    /// Meshes the URDF names (OBJ), by file name.
    meshes: &'static [(&'static str, &'static [u8])],
}

/// `asset!(name, dir, stem)`: the files `assets/<dir>/<stem>.urdf` and `.yaml`.
macro_rules! asset {
    ($name:literal, $dir:literal, $stem:literal $(, $mesh:literal)*) => {
        Asset {
            name: $name,
            urdf: (
                concat!($stem, ".urdf"),
                include_str!(concat!("../../assets/", $dir, "/", $stem, ".urdf")),
            ),
            sidecar: (
                concat!($stem, ".yaml"),
                include_str!(concat!("../../assets/", $dir, "/", $stem, ".yaml")),
            ),
            meshes: &[$(($mesh, include_bytes!(concat!("../../assets/", $dir, "/", $mesh)))),*],
        }
    };
}

const ASSETS: &[Asset] = &[
    asset!("robotiq-2f85", "robotiq_2f85", "robotiq_2f85"),
    // The Franka Emika hand's URDF and meshes are from pybullet_data (Apache-2.0, see
    // assets/franka_panda_hand/LICENSE.txt).
    asset!(
        "panda-hand",
        "franka_panda_hand",
        "panda_hand",
        "hand.obj",
        "finger.obj"
    ),
    asset!("barrett", "barrett", "barrett"),
    asset!("velvet", "velvet", "velvet"),
    asset!("bop", "bop", "bop"),
    asset!("frog", "frog", "frog"),
];

/// A built-in gripper by name.
pub fn builtin(name: &str) -> Option<Gripper> {
    if name == "modular" {
        // The default modular gripper: two opposing fingers of two Y1 modules each.
        return crate::modular::modular(&crate::modular::ModularDescription {
            base: crate::modular::BaseType::Opposable,
            fingers: vec![2, 2],
            module: crate::modular::ModuleSpec::Y1,
            twist: 0.0,
        })
        .ok();
    }
    let asset = ASSETS.iter().find(|a| a.name == name)?;
    let meshes = |file: &str| match asset.meshes.iter().find(|(n, _)| *n == file) {
        Some((_, bytes)) => parse_mesh(bytes, MeshFormat::Obj, file),
        None => Err(MeshError::invalid(
            file,
            "no such mesh among the built-in's files",
        )),
    };
    let label = |file: &str| format!("{file} (built-in)");
    let g = gripper_from_urdf(
        &label(asset.urdf.0),
        asset.urdf.1,
        &label(asset.sidecar.0),
        asset.sidecar.1,
        &meshes,
    );
    // The assets are fixed at build time and loaded by every test run.
    Some(g.unwrap_or_else(|e| panic!("the built-in {name} is invalid: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_but_modular_is_an_asset_and_every_asset_is_named() {
        let stored: Vec<&str> = ASSETS.iter().map(|a| a.name).collect();
        let named: Vec<&str> = NAMES.iter().copied().filter(|n| *n != "modular").collect();
        assert_eq!(stored, named);
        for a in ASSETS {
            assert_eq!(builtin(a.name).map(|g| g.name), Some(a.name.to_string()));
        }
    }

    #[test]
    fn the_jaw_asset_describes_the_85_mm_jaw_and_its_two_icr_models() {
        let g = builtin("robotiq-2f85").unwrap();
        assert!((g.max_jaw_opening().unwrap() - 0.085).abs() < 1e-12);
        assert_eq!(g.X_EG.translation.z, 0.15);
        assert_eq!(g.planner.as_deref(), Some("antipodal"));
        let sets: Vec<(&str, usize)> = g
            .contact_sets
            .iter()
            .map(|s| (s.name.as_str(), s.contacts.len()))
            .collect();
        assert_eq!(sets, [("pinch", 30), ("pinch-line", 6)]);
        assert_eq!(g.joints[1].mimic.map(|m| m.joint), Some(0));
        assert_eq!(g.joints[0].effort, Some(235.0));
    }

    #[test]
    fn the_belt_and_soft_hands_keep_their_documented_parts() {
        let velvet = builtin("velvet").unwrap();
        assert_eq!(velvet.planner.as_deref(), Some("normal"));
        let sets: Vec<&str> = velvet
            .contact_sets
            .iter()
            .map(|s| s.name.as_str())
            .collect();
        assert_eq!(sets, ["pinch", "envelope"]);
        let bop = builtin("bop").unwrap();
        assert!((bop.max_jaw_opening().unwrap() - 0.12).abs() < 1e-12);
        let frog = builtin("frog").unwrap();
        assert_eq!(frog.links.len(), 16);
        let springs = frog.joints.iter().filter(|j| j.spring.is_some()).count();
        assert_eq!(springs, 10);
    }
}
