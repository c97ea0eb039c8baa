//! The selection configuration (YAML): the robot, the gripper's mounting, the cascade of
//! heuristics and the mode.

use graspkit_spatial::PoseJson;
use serde::Deserialize;

/// A whole `select.yaml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SelectConfig {
    pub robot: RobotSpec,
    /// `X_TE`: the gripper's mount frame E in the robot's tip frame T (default: identity,
    /// as for the Panda, whose `panda_hand` link is the built-in hand's E).
    #[serde(default)]
    pub tool: Option<PoseJson>,
    /// Joint values the arm is at now (IK starts there; the default reference pose is
    /// its grasp frame). Default: the arm's home configuration.
    #[serde(default)]
    pub current_joints: Option<Vec<f64>>,
    pub heuristics: Vec<Heuristic>,
    #[serde(default)]
    pub mode: Mode,
}

/// Which arm.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum RobotSpec {
    /// A built-in arm: `panda`, `ur5` or `ur10`.
    Builtin { builtin: String },
    /// A URDF (relative paths from the configuration file's folder).
    Urdf {
        urdf: String,
        base_link: String,
        tip_link: String,
    },
}

/// One step of the cascade. Filters discard; scorers add `weight × cost` (costs are
/// unitless, about 0–1).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Heuristic {
    /// An IK solution must exist within the joint limits minus `margin` (radians).
    JointSpaceFilter {
        #[serde(default)]
        margin: f64,
    },
    /// The open gripper at the pre-grasp (backed off `pregrasp_offset` metres along −z of
    /// G) and the closed gripper at the grasp must not touch the scene.
    CollisionFilter {
        #[serde(default = "default_pregrasp")]
        pregrasp_offset: f64,
    },
    /// Distance from the reference frame to the grasp frame, metres.
    EuclideanDistance {
        weight: f64,
    },
    /// The grasp's distance from the reference along the reference's z (its depth), metres.
    DepthDistance {
        weight: f64,
    },
    /// |roll|, |pitch|, |yaw| of the grasp frame relative to the reference (Z-Y-X Euler),
    /// over π.
    RollDistance {
        weight: f64,
    },
    PitchDistance {
        weight: f64,
    },
    YawDistance {
        weight: f64,
    },
    /// The grasp's planner energy over the largest among the candidates (Velvet).
    GraspEnergy {
        weight: f64,
    },
    /// 1 − cos of the angle between the current wrist orientation and the grasp's (Velvet).
    OrientationChange {
        weight: f64,
    },
    /// 1 − epsilon / the best epsilon among the candidates.
    Quality {
        weight: f64,
    },
}

fn default_pregrasp() -> f64 {
    0.10
}

impl Heuristic {
    /// The name used in the configuration and in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Heuristic::JointSpaceFilter { .. } => "joint_space_filter",
            Heuristic::CollisionFilter { .. } => "collision_filter",
            Heuristic::EuclideanDistance { .. } => "euclidean_distance",
            Heuristic::DepthDistance { .. } => "depth_distance",
            Heuristic::RollDistance { .. } => "roll_distance",
            Heuristic::PitchDistance { .. } => "pitch_distance",
            Heuristic::YawDistance { .. } => "yaw_distance",
            Heuristic::GraspEnergy { .. } => "grasp_energy",
            Heuristic::OrientationChange { .. } => "orientation_change",
            Heuristic::Quality { .. } => "quality",
        }
    }

    pub fn is_filter(&self) -> bool {
        matches!(
            self,
            Heuristic::JointSpaceFilter { .. } | Heuristic::CollisionFilter { .. }
        )
    }
}

/// How the ranking ends.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Rank every grasp; report the best `top` that pass every filter.
    #[default]
    Best,
    /// Rank by score and stop at the first grasp that passes every filter.
    FirstFeasible,
}
