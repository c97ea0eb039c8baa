//! A Robotiq 2F-85-like parallel jaw (the collision envelope, not the CAD), read from its
//! URDF and grasp-metadata sidecar embedded in the binary — through the same reader a
//! user's gripper file goes through. The model is described in the URDF's header.

use crate::model::Gripper;
use crate::urdf::gripper_from_urdf;
use graspkit_geometry::MeshError;

const URDF: &str = include_str!("../../assets/robotiq_2f85/robotiq_2f85.urdf");
const SIDECAR: &str = include_str!("../../assets/robotiq_2f85/robotiq_2f85.yaml");

pub fn robotiq_2f85() -> Gripper {
    // Box links only: no mesh to resolve.
    let no_meshes = |name: &str| Err(MeshError::invalid(name, "the built-in jaw has no meshes"));
    gripper_from_urdf(
        "robotiq_2f85.urdf (built-in)",
        URDF,
        "robotiq_2f85.yaml (built-in)",
        SIDECAR,
        &no_meshes,
    )
    .expect("the built-in robotiq-2f85 is valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_asset_describes_the_85_mm_jaw_and_its_two_icr_models() {
        let g = robotiq_2f85();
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
}
