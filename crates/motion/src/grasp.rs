//! A grasp's whole motion, as the Velvet paper's online phase needs it (§III-B: the first
//! grasp with IK, no collision and a collision-free arm plan): transit from the start
//! configuration to the pre-grasp (RRT-Connect, hand at its pre-grasp posture), a straight
//! approach along the grasp's z to the grasp (the links that touch the object at the grasp
//! may touch it), then a straight lift with the object held (its convex hull carried by
//! the hand, the gripper closed on it). Cheap stages first: the lift and approach lines
//! fail more often than transit, and cost a few IK solves.

use crate::cartesian::{LineFailure, LineSettings, check_line, line_path, straight_line};
use crate::edge::SweepBound;
use crate::model::{ArmModel, BodyGroup, hull_shape};
use crate::plan::{PlanFailure, PlanSettings, plan_path};
use crate::timing::{DEFAULT_ACCELERATION, TimedPath, time_path};
use crate::world::{Obstacle, ObstacleShape, Scratch, World};
use graspkit_gripper::Gripper;
use graspkit_spatial::{Pose, Vec3};
use serde::{Deserialize, Serialize};

/// A stage of the grasp motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    /// The arm at the grasp, hand open.
    Grasp,
    Approach,
    Lift,
    Transit,
}

impl Stage {
    pub fn name(self) -> &'static str {
        match self {
            Stage::Grasp => "grasp",
            Stage::Approach => "approach",
            Stage::Lift => "lift",
            Stage::Transit => "transit",
        }
    }
}

/// Why a grasp has no motion: the stage and what stopped it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}: {reason}", stage.name())]
pub struct MotionRejection {
    pub stage: Stage,
    pub reason: String,
}

/// The scene and the hand, fixed for many grasps.
pub struct GraspProblem<'a> {
    /// The arm's bodies (any gripper bodies in it are replaced).
    pub arm: &'a ArmModel,
    pub gripper: &'a Gripper,
    /// `X_TE`: the gripper's mount in the arm's tip frame.
    pub X_TE: Pose,
    /// Obstacles in B, the grasped object among them.
    pub obstacles: &'a [Obstacle],
    /// Which obstacle is grasped (None: nothing is carried and nothing may be touched).
    pub target: Option<usize>,
}

/// One grasp to move to.
pub struct GraspQuery<'a> {
    /// The arm's joints now.
    pub start: &'a [f64],
    /// The arm's joints at the grasp (its IK solution).
    pub q_grasp: &'a [f64],
    /// The gripper's joints before closing and at the grasp.
    pub hand_open: &'a [f64],
    pub hand_closed: &'a [f64],
    /// Back-off of the pre-grasp along −z of the grasp frame (metres).
    pub pregrasp_offset: f64,
    /// The lift, in B (metres).
    pub lift: Vec3,
}

/// Settings of the whole motion.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionSettings {
    pub plan: PlanSettings,
    pub line: LineSettings,
    /// Per-joint acceleration limits (None: [`DEFAULT_ACCELERATION`] for every joint).
    pub acceleration: Option<Vec<f64>>,
}

/// A grasp's motion: joint waypoints of each stage and the whole path timed.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspMotion {
    /// Start → pre-grasp.
    pub transit: Vec<Vec<f64>>,
    /// Pre-grasp → grasp.
    pub approach: Vec<Vec<f64>>,
    /// Grasp → lifted.
    pub lift: Vec<Vec<f64>>,
    /// The three joined, timed within the arm's velocity and acceleration limits.
    pub timed: TimedPath,
    /// Full-arm collision checks made (all stages).
    pub checks: u64,
}

/// The hand's links that touch the object at the grasp (within 2 mm), by name.
fn touching_links(closed: &ArmModel, object: &Obstacle, q_grasp: &[f64]) -> Vec<String> {
    let world = World::new(closed.clone(), vec![object.clone()]);
    world
        .bodies_near(q_grasp, BodyGroup::Gripper, 0, 2e-3)
        .into_iter()
        .map(|b| world.model.bodies[b].name.clone())
        .collect()
}

/// The world with the hand open and the touching links exempt from the target.
fn approach_world(problem: &GraspProblem, open: ArmModel, touching: &[String]) -> World {
    let mut world = World::new(open, problem.obstacles.to_vec());
    if let Some(t) = problem.target {
        for b in 0..world.model.bodies.len() {
            let body = &world.model.bodies[b];
            if body.group == BodyGroup::Gripper && touching.contains(&body.name) {
                world.set_exempt(b, t, true);
            }
        }
    }
    world
}

/// How far the object rises before it may no longer touch what it stood on (metres).
pub const SUPPORT_CLEARANCE: f64 = 0.01;

/// The worlds after the grasp: hand closed, the target carried (its hull) and no longer an
/// obstacle; then the same with the object allowed to touch what it touches at the grasp
/// (its support, for the lift's first [`SUPPORT_CLEARANCE`]).
fn lift_worlds(
    problem: &GraspProblem,
    model: ArmModel,
    q_grasp: &[f64],
) -> Result<(World, World), MotionRejection> {
    let lifted = lift_world(problem, model, q_grasp)?;
    let mut resting = lifted.clone();
    let mut s = Scratch::default();
    for b in 0..resting.model.bodies.len() {
        if resting.model.bodies[b].group != BodyGroup::Held {
            continue;
        }
        for o in 0..resting.obstacles.len() {
            if !resting
                .bodies_near(q_grasp, BodyGroup::Held, o, 0.0)
                .is_empty()
            {
                resting.set_exempt(b, o, true);
            }
        }
    }
    // Anything else at the grasp (an arm link on a neighbour) is still a collision.
    if let Some(hit) = resting.first_hit(q_grasp, &mut s) {
        return Err(MotionRejection {
            stage: Stage::Lift,
            reason: hit.to_string(),
        });
    }
    Ok((lifted, resting))
}

fn lift_world(
    problem: &GraspProblem,
    mut model: ArmModel,
    q_grasp: &[f64],
) -> Result<World, MotionRejection> {
    let mut obstacles = problem.obstacles.to_vec();
    if let Some(t) = problem.target {
        let object = obstacles.remove(t);
        let points: Vec<Vec3> = match &object.shape {
            ObstacleShape::Convex(s) => s
                .as_convex_polyhedron()
                .map(|c| c.points().to_vec())
                .unwrap_or_else(|| {
                    let aabb = s.compute_local_aabb();
                    aabb.vertices().to_vec()
                }),
            ObstacleShape::Mesh(m) => m.shape().vertices().to_vec(),
        };
        let hull = hull_shape(&points).ok_or_else(|| MotionRejection {
            stage: Stage::Lift,
            reason: format!("{} spans no volume", object.name),
        })?;
        let X_BT = model.chain.fk(q_grasp);
        model.attach(&object.name, hull, &(X_BT.inverse() * object.X_BS));
    }
    Ok(World::new(model, obstacles))
}

fn line_rejection(stage: Stage, e: LineFailure) -> MotionRejection {
    MotionRejection {
        stage,
        reason: e.to_string(),
    }
}

/// The motion to one grasp, or the first stage that has none.
pub fn plan_grasp_motion(
    problem: &GraspProblem,
    q: &GraspQuery,
    settings: &MotionSettings,
) -> Result<GraspMotion, MotionRejection> {
    let hand = |posture: &[f64]| {
        problem
            .arm
            .clone()
            .with_gripper(problem.gripper, &problem.X_TE, posture)
            .map_err(|e| MotionRejection {
                stage: Stage::Grasp,
                reason: e.to_string(),
            })
    };
    let (open, closed) = (hand(q.hand_open)?, hand(q.hand_closed)?);
    if let Err(e) = crate::plan::check_limits(&World::new(open.clone(), vec![]), "grasp", q.q_grasp)
    {
        return Err(MotionRejection {
            stage: Stage::Grasp,
            reason: e.to_string(),
        });
    }
    let touching = match problem.target {
        Some(t) => touching_links(&closed, &problem.obstacles[t], q.q_grasp),
        None => Vec::new(),
    };
    let approach = approach_world(problem, open, &touching);
    let bound = SweepBound::new(&approach.model);
    let mut scratch = Scratch::default();
    if let Some(hit) = approach.first_hit(q.q_grasp, &mut scratch) {
        return Err(MotionRejection {
            stage: Stage::Grasp,
            reason: hit.to_string(),
        });
    }
    let chain = &approach.model.chain;
    let X_BT = chain.fk(q.q_grasp);
    let X_TG = problem.X_TE * problem.gripper.X_EG();
    let back = (X_BT * X_TG).rotation * Vec3::new(0.0, 0.0, -q.pregrasp_offset);
    let X_BT_pre = Pose::from_parts(X_BT.translation + back, X_BT.rotation);
    let mut approach_path = straight_line(&approach, &bound, q.q_grasp, &X_BT_pre, &settings.line)
        .map_err(|e| line_rejection(Stage::Approach, e))?;
    approach_path.reverse();
    let (lifted, resting) = lift_worlds(problem, closed, q.q_grasp)?;
    let lift_bound = SweepBound::new(&lifted.model);
    let X_BT_lift = Pose::from_parts(X_BT.translation + q.lift, X_BT.rotation);
    let lift_path = line_path(&lifted.model.chain, q.q_grasp, &X_BT_lift, &settings.line)
        .map_err(|e| line_rejection(Stage::Lift, e))?;
    // The object may touch what it stands on until it has risen SUPPORT_CLEARANCE.
    let clear = lift_path
        .iter()
        .position(|p| {
            (lifted.model.chain.fk(p).translation - X_BT.translation).length() >= SUPPORT_CLEARANCE
        })
        .unwrap_or(lift_path.len() - 1);
    check_line(&resting, &lift_bound, &lift_path, 0..clear + 1)
        .and_then(|()| check_line(&lifted, &lift_bound, &lift_path, clear..lift_path.len()))
        .map_err(|e| line_rejection(Stage::Lift, e))?;
    // Transit: the hand open, the object an obstacle to everything.
    let mut transit_world = approach.clone();
    transit_world.clear_exemptions();
    let transit = plan_path(
        &transit_world,
        &bound,
        q.start,
        &approach_path[0],
        &settings.plan,
    )
    .map_err(|e: PlanFailure| MotionRejection {
        stage: Stage::Transit,
        reason: e.to_string(),
    })?;
    // Transit edges were checked with grown bodies and the lines with the true ones at
    // 1 mm: no re-check needed (the tests re-check independently).
    let checks = scratch.checks + transit.checks;
    let joints = &transit_world.model.chain.joints;
    let velocity: Vec<f64> = joints.iter().map(|j| j.velocity).collect();
    let acceleration = settings
        .acceleration
        .clone()
        .unwrap_or_else(|| vec![DEFAULT_ACCELERATION; joints.len()]);
    let mut all = transit.waypoints.clone();
    all.extend(approach_path.iter().skip(1).cloned());
    all.extend(lift_path.iter().skip(1).cloned());
    Ok(GraspMotion {
        timed: time_path(&all, &velocity, &acceleration),
        transit: transit.waypoints,
        approach: approach_path,
        lift: lift_path,
        checks,
    })
}
