//! The Franka Emika hand, loaded from its URDF and meshes (pybullet_data, Apache-2.0),
//! embedded in the binary with its grasp-metadata sidecar.

use crate::model::Gripper;
use crate::urdf::gripper_from_urdf;
use graspkit_geometry::{MeshError, MeshFormat, parse_mesh};

const URDF: &str = include_str!("../../assets/franka_panda_hand/panda_hand.urdf");
const SIDECAR: &str = include_str!("../../assets/franka_panda_hand/panda_hand.yaml");
const HAND: &[u8] = include_bytes!("../../assets/franka_panda_hand/hand.obj");
const FINGER: &[u8] = include_bytes!("../../assets/franka_panda_hand/finger.obj");

pub fn panda_hand() -> Gripper {
    let meshes = |name: &str| {
        let bytes = match name {
            "hand.obj" => HAND,
            "finger.obj" => FINGER,
            other => return Err(MeshError::invalid(other, "no such embedded mesh")),
        };
        parse_mesh(bytes, MeshFormat::Obj, name)
    };
    gripper_from_urdf(
        "panda_hand.urdf (built-in)",
        URDF,
        "panda_hand.yaml (built-in)",
        SIDECAR,
        &meshes,
    )
    .expect("the built-in panda-hand is valid")
}
