//! Straight-line Cartesian motion of the tip: the tip pose interpolated from where it is
//! to a goal (position linearly, orientation by slerp) in small steps, each solved by IK
//! from the previous joints, so the hand moves along the line (an approach from the
//! pre-grasp, a lift), then the joint path collision-checked.

use crate::edge::{Resolution, SweepBound, path_hit};
use crate::world::{Hit, Scratch, World};
use graspkit_robot::IkOptions;
use graspkit_spatial::Pose;

/// Settings of a straight-line move.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineSettings {
    /// Largest tip step between IK solves: metres and radians.
    pub step: f64,
    pub angle_step: f64,
    /// Largest joint change allowed between two steps (radians): more means the IK jumped
    /// to another branch and the hand would leave the line.
    pub max_joint_jump: f64,
    /// Keep this far inside the joint limits (radians).
    pub margin: f64,
}

impl Default for LineSettings {
    fn default() -> Self {
        LineSettings {
            step: 0.005,
            angle_step: 0.05,
            max_joint_jump: 0.2,
            margin: 0.0,
        }
    }
}

/// Why a straight-line move failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LineFailure {
    #[error("no IK solution {percent:.0} % along the line")]
    Unreachable { percent: f64 },
    #[error("the IK jumped {jump:.2} rad in {joint} {percent:.0} % along the line")]
    Jump {
        percent: f64,
        joint: String,
        jump: f64,
    },
    #[error("{hit} {percent:.0} % along the line")]
    Collision { percent: f64, hit: Hit },
}

/// Joint waypoints moving the tip from its pose at `q_start` straight to `X_BT_goal`,
/// collision-checked.
pub fn straight_line(
    world: &World,
    bound: &SweepBound,
    q_start: &[f64],
    X_BT_goal: &Pose,
    settings: &LineSettings,
) -> Result<Vec<Vec<f64>>, LineFailure> {
    let path = line_path(&world.model.chain, q_start, X_BT_goal, settings)?;
    check_line(world, bound, &path, 0..path.len())?;
    Ok(path)
}

/// The first contact on the waypoints `path[part]` as a failure placed along the whole
/// line.
pub fn check_line(
    world: &World,
    bound: &SweepBound,
    path: &[Vec<f64>],
    part: std::ops::Range<usize>,
) -> Result<(), LineFailure> {
    let n = (path.len() - 1).max(1) as f64;
    let from = part.start;
    // Lines end in contact (the grasp, the object on the table): checked with the true
    // bodies, finely (grown bodies would find the fingers on the object at the grasp).
    match path_hit(
        world,
        bound,
        &path[part],
        &Resolution::VERIFY,
        &mut Scratch::default(),
    ) {
        Some((i, t, hit)) => Err(LineFailure::Collision {
            percent: 100.0 * ((from + i) as f64 + t) / n,
            hit,
        }),
        None => Ok(()),
    }
}

/// Joint waypoints moving the tip from its pose at `q_start` straight to `X_BT_goal`, by
/// IK from each step's joints (not collision-checked).
pub fn line_path(
    chain: &graspkit_robot::SerialChain,
    q_start: &[f64],
    X_BT_goal: &Pose,
    settings: &LineSettings,
) -> Result<Vec<Vec<f64>>, LineFailure> {
    let X_BT_start = chain.fk(q_start);
    let distance = (X_BT_goal.translation - X_BT_start.translation).length();
    let angle = graspkit_robot::rotation_vector(X_BT_start.rotation.inverse() * X_BT_goal.rotation)
        .length();
    let n = ((distance / settings.step)
        .max(angle / settings.angle_step)
        .ceil() as usize)
        .max(1);
    let options = IkOptions {
        attempts: 1,
        margin: settings.margin,
        ..IkOptions::default()
    };
    let mut path = vec![q_start.to_vec()];
    for i in 1..=n {
        let t = i as f64 / n as f64;
        let target = Pose::from_parts(
            X_BT_start.translation.lerp(X_BT_goal.translation, t),
            X_BT_start.rotation.slerp(X_BT_goal.rotation, t),
        );
        let previous = path.last().expect("the start");
        let percent = 100.0 * t;
        let Some(s) = graspkit_robot::solve(chain, &target, Some(previous), &options) else {
            return Err(LineFailure::Unreachable { percent });
        };
        let (k, jump) = previous
            .iter()
            .zip(&s.q)
            .map(|(a, b)| (b - a).abs())
            .enumerate()
            .fold(
                (0, 0.0),
                |best, (k, d)| if d > best.1 { (k, d) } else { best },
            );
        if jump > settings.max_joint_jump {
            return Err(LineFailure::Jump {
                percent,
                joint: chain.joints[k].name.clone(),
                jump,
            });
        }
        path.push(s.q);
    }
    Ok(path)
}
