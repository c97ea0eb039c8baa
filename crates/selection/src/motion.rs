//! The motion-plan filter: the whole arm, the gripper at the grasp's joints and the
//! carried object must get from the current joints to the grasp and lift it
//! (`graspkit-motion`), as the Velvet paper's online phase requires of its first feasible
//! grasp.

use crate::config::{MotionPlan, RobotSpec};
use crate::{ConfigError, Scene};
use graspkit_motion::grasp::{GraspProblem, GraspQuery, MotionSettings};
use graspkit_motion::{ArmModel, GraspMotion, MotionRejection, PlanSettings};
use graspkit_robot::SerialChain;
use graspkit_spatial::Pose;
use std::path::Path;

/// The arm's collision model for `spec` (its chain already read): the Panda's meshes, the
/// UR arms' capsules, or a URDF's collision elements with meshes found beside the URDF.
pub(crate) fn arm_model(
    spec: &RobotSpec,
    chain: &SerialChain,
    dir: &Path,
) -> Result<ArmModel, ConfigError> {
    let err = |message: String| ConfigError {
        file: "robot".into(),
        place: "robot".into(),
        message,
    };
    match spec {
        RobotSpec::Builtin { builtin } => Ok(match builtin.as_str() {
            "ur10" => ArmModel::ur(&graspkit_robot::ur::UR10),
            "ur5" => ArmModel::ur(&graspkit_robot::ur::UR5),
            _ => ArmModel::panda(),
        }),
        RobotSpec::Urdf { urdf, .. } => {
            let path = dir.join(urdf);
            let load = graspkit_gripper::urdf::file_mesh_source(&path, &[]);
            ArmModel::from_chain(chain.clone(), &load).map_err(|e| err(e.to_string()))
        }
    }
}

/// What the selector hands the motion planner for one grasp.
pub(crate) struct MotionInputs<'a> {
    pub arm: &'a ArmModel,
    pub gripper: &'a graspkit_gripper::Gripper,
    pub X_TE: Pose,
    pub scene: &'a Scene,
    pub target: Option<usize>,
    pub start: &'a [f64],
}

/// Plans transit, approach and lift to a grasp whose arm joints are `q_grasp`, the hand
/// at `[before closing, at the grasp]`.
pub(crate) fn plan_motion(
    inputs: &MotionInputs,
    settings: &MotionPlan,
    q_grasp: &[f64],
    [hand_open, hand_closed]: [&[f64]; 2],
) -> Result<GraspMotion, MotionRejection> {
    let problem = GraspProblem {
        arm: inputs.arm,
        gripper: inputs.gripper,
        X_TE: inputs.X_TE,
        obstacles: &inputs.scene.motion,
        target: inputs.target,
    };
    let query = GraspQuery {
        start: inputs.start,
        q_grasp,
        hand_open,
        hand_closed,
        pregrasp_offset: settings.pregrasp_offset,
        lift: settings.lift,
    };
    let motion_settings = MotionSettings {
        plan: PlanSettings {
            time_limit: settings.time_limit,
            seed: settings.seed,
            ..PlanSettings::default()
        },
        ..MotionSettings::default()
    };
    graspkit_motion::plan_grasp_motion(&problem, &query, &motion_settings)
}
