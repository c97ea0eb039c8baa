//! A BarrettHand-like three-finger hand (the collision envelope, not the CAD), read from
//! its URDF and grasp-metadata sidecar embedded in the binary — through the same reader a
//! user's gripper file goes through. The model is described in the URDF's header.

use crate::model::Gripper;
use crate::urdf::gripper_from_urdf;
use graspkit_geometry::MeshError;

const URDF: &str = include_str!("../../assets/barrett/barrett.urdf");
const SIDECAR: &str = include_str!("../../assets/barrett/barrett.yaml");

pub fn barrett() -> Gripper {
    // Box links only: no mesh to resolve.
    let no_meshes = |name: &str| Err(MeshError::invalid(name, "the built-in hand has no meshes"));
    gripper_from_urdf(
        "barrett.urdf (built-in)",
        URDF,
        "barrett.yaml (built-in)",
        SIDECAR,
        &no_meshes,
    )
    .expect("the built-in barrett is valid")
}
