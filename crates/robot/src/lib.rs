//! Serial robot arms for grasp selection: a chain from URDF (the Franka Panda is built in)
//! or from DH parameters (UR5, UR10), forward kinematics, geometric Jacobians, numerical IK
//! within joint limits ([`ik`]) and the UR arms' closed-form IK ([`ur`]). Poses are
//! `X_BT`: the tip frame T in the base frame B, metres and unit quaternions.

pub mod chain;
pub mod ik;
pub mod links;
pub mod ur;

pub use chain::{ChainJoint, DEFAULT_JOINT_VELOCITY, SerialChain};
pub use graspkit_spatial::JointKind;
pub use ik::{IkOptions, IkSolution, pose_distance, rotation_vector, solve};
pub use links::{ChainLink, LinkCollision, LinkFrame, LinkGeometry};

/// A robot description that could not be used, with its source named.
#[derive(Debug, thiserror::Error)]
#[error("{source_name}: {message}")]
pub struct RobotError {
    pub source_name: String,
    pub message: String,
}

/// The Franka Emika Panda's URDF (pybullet_data, Apache-2.0: `assets/franka_panda/LICENSE.txt`).
pub const PANDA_URDF: &str = include_str!("../assets/franka_panda/panda.urdf");

/// The Panda URDF's collision meshes (OBJ), by the file name the URDF gives
/// (`package://meshes/collision/link3.obj`); None for any other name.
pub fn panda_collision_mesh(filename: &str) -> Option<&'static [u8]> {
    macro_rules! meshes {
        ($($name:literal),*) => {
            match filename.strip_prefix("package://meshes/collision/")? {
                $($name => Some(include_bytes!(concat!("../assets/franka_panda/meshes/collision/", $name))),)*
                _ => None,
            }
        };
    }
    meshes!(
        "link0.obj",
        "link1.obj",
        "link2.obj",
        "link3.obj",
        "link4.obj",
        "link5.obj",
        "link6.obj",
        "link7.obj",
        "hand.obj",
        "finger.obj"
    )
}

/// The Panda arm from `panda_link0` to `panda_hand` (the hand's mount frame, where the
/// built-in `panda-hand` gripper's frame E sits): 7 revolute joints.
pub fn panda() -> SerialChain {
    // The embedded URDF is checked by this crate's tests.
    SerialChain::from_urdf("panda.urdf", PANDA_URDF, "panda_link0", "panda_hand")
        .expect("the embedded Panda URDF is valid")
}
