//! The selection configuration (YAML): the robot, the gripper's mounting, the cascade of
//! heuristics and the mode.

use graspkit_spatial::{PoseJson, Xyz};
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
    /// The gripper before closing (the grasp's pre-grasp posture, else open) at the
    /// pre-grasp (backed off `pregrasp_offset` metres along −z of G) and the closed gripper
    /// at the grasp must not touch the scene.
    CollisionFilter {
        #[serde(default = "default_pregrasp")]
        pregrasp_offset: f64,
    },
    /// The whole arm must get there and away (the Velvet paper's "feasible": IK, no
    /// collision, a collision-free arm plan): from the current joints, a transit to the
    /// pre-grasp (`pregrasp_offset` metres back along −z of G) planned by RRT-Connect
    /// within `time_limit` seconds (seeded by `seed`), a straight approach, and a straight
    /// `lift` (metres, in B) carrying the object: arm links, the gripper at its joint values
    /// and the object checked against the scene and each other.
    MotionPlanFilter {
        #[serde(default = "default_pregrasp")]
        pregrasp_offset: f64,
        #[serde(default = "default_lift")]
        lift: Xyz,
        #[serde(default = "default_time_limit")]
        time_limit: f64,
        /// Seconds of motion planning one selection may spend over all its grasps; the
        /// grasps left when it is spent are rejected with that reason (a selection, and a
        /// service's request, always ends).
        #[serde(default = "default_total_time_limit")]
        total_time_limit: f64,
        #[serde(default)]
        seed: u64,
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

fn default_lift() -> Xyz {
    Xyz {
        x: 0.0,
        y: 0.0,
        z: 0.10,
    }
}

fn default_time_limit() -> f64 {
    0.5
}

fn default_total_time_limit() -> f64 {
    5.0
}

impl Heuristic {
    /// The name used in the configuration and in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Heuristic::JointSpaceFilter { .. } => "joint_space_filter",
            Heuristic::CollisionFilter { .. } => "collision_filter",
            Heuristic::MotionPlanFilter { .. } => "motion_plan_filter",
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
        matches!(self.step(), Step::Filter(_))
    }

    /// What the step does in the cascade: filter, or score with a weight.
    pub fn step(&self) -> Step {
        let score = |scorer, weight| Step::Score { scorer, weight };
        match *self {
            Heuristic::JointSpaceFilter { margin } => Step::Filter(Filter::JointSpace { margin }),
            Heuristic::CollisionFilter { pregrasp_offset } => {
                Step::Filter(Filter::Collision { pregrasp_offset })
            }
            Heuristic::MotionPlanFilter {
                pregrasp_offset,
                lift,
                time_limit,
                total_time_limit,
                seed,
            } => Step::Filter(Filter::MotionPlan(MotionPlan {
                pregrasp_offset,
                lift: lift.into(),
                time_limit,
                total_time_limit,
                seed,
            })),
            Heuristic::EuclideanDistance { weight } => score(Scorer::EuclideanDistance, weight),
            Heuristic::DepthDistance { weight } => score(Scorer::DepthDistance, weight),
            Heuristic::RollDistance { weight } => score(Scorer::RollDistance, weight),
            Heuristic::PitchDistance { weight } => score(Scorer::PitchDistance, weight),
            Heuristic::YawDistance { weight } => score(Scorer::YawDistance, weight),
            Heuristic::GraspEnergy { weight } => score(Scorer::GraspEnergy, weight),
            Heuristic::OrientationChange { weight } => score(Scorer::OrientationChange, weight),
            Heuristic::Quality { weight } => score(Scorer::Quality, weight),
        }
    }
}

/// A cascade step as the selector runs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step {
    Filter(Filter),
    Score { scorer: Scorer, weight: f64 },
}

/// A check a grasp must pass, run in rank order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// An IK solution within the joint limits minus `margin` (radians).
    JointSpace { margin: f64 },
    /// No link of the hand before closing (its pre-grasp posture, else open) at the
    /// pre-grasp (`pregrasp_offset` metres back along −z of G) or of the closed hand at the
    /// grasp touches the scene.
    Collision { pregrasp_offset: f64 },
    /// Transit, approach and lift planned for the whole arm.
    MotionPlan(MotionPlan),
}

/// The motion-plan filter's settings (see [`Heuristic::MotionPlanFilter`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionPlan {
    /// Metres back along −z of G.
    pub pregrasp_offset: f64,
    /// Metres, in B.
    pub lift: graspkit_spatial::Vec3,
    /// Seconds for the transit's RRT-Connect.
    pub time_limit: f64,
    /// Seconds of motion planning per selection.
    pub total_time_limit: f64,
    pub seed: u64,
}

impl Filter {
    pub fn name(self) -> &'static str {
        match self {
            Filter::JointSpace { .. } => "joint_space_filter",
            Filter::Collision { .. } => "collision_filter",
            Filter::MotionPlan(_) => "motion_plan_filter",
        }
    }
}

/// A unitless cost (about 0–1) of a grasp, weighted into its rank.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scorer {
    EuclideanDistance,
    DepthDistance,
    RollDistance,
    PitchDistance,
    YawDistance,
    GraspEnergy,
    OrientationChange,
    Quality,
}

/// What the scorers look at for one grasp.
#[derive(Clone, Copy, Debug)]
pub struct ScoreInputs {
    /// `X_RG`: the grasp frame in the reference frame R.
    pub translation: graspkit_spatial::Vec3,
    /// Z-Y-X Euler angles of `X_RG`, radians.
    pub roll: f64,
    pub pitch: f64,
    pub yaw: f64,
    /// The rotation angle of `X_RG`, radians.
    pub angle: f64,
    /// The grasp's energy over the largest among the candidates (0 when unknown).
    pub energy_ratio: f64,
    /// The grasp's epsilon over the best among the candidates (1 when none has any).
    pub quality_ratio: f64,
}

impl Scorer {
    pub fn name(self) -> &'static str {
        match self {
            Scorer::EuclideanDistance => "euclidean_distance",
            Scorer::DepthDistance => "depth_distance",
            Scorer::RollDistance => "roll_distance",
            Scorer::PitchDistance => "pitch_distance",
            Scorer::YawDistance => "yaw_distance",
            Scorer::GraspEnergy => "grasp_energy",
            Scorer::OrientationChange => "orientation_change",
            Scorer::Quality => "quality",
        }
    }

    /// The cost before weighting (see [`Heuristic`] for each one's definition).
    pub fn cost(self, x: &ScoreInputs) -> f64 {
        use std::f64::consts::PI;
        match self {
            Scorer::EuclideanDistance => x.translation.length(),
            Scorer::DepthDistance => x.translation.z.abs(),
            Scorer::RollDistance => x.roll.abs() / PI,
            Scorer::PitchDistance => x.pitch.abs() / PI,
            Scorer::YawDistance => x.yaw.abs() / PI,
            Scorer::GraspEnergy => x.energy_ratio,
            Scorer::OrientationChange => 1.0 - x.angle.cos(),
            Scorer::Quality => 1.0 - x.quality_ratio,
        }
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
