//! How a simulated joint is driven: the drive kinds and the rapier motor settings that
//! realise them.

use graspkit_gripper::JointKind;
use rapier3d_f64::prelude::*;

/// How one joint is driven.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointDrive {
    /// Velocity `target` (m/s or rad/s) with the force or torque capped at `max_effort`
    /// (N or N·m): once blocked, the joint pushes with `max_effort`.
    Velocity { target: f64, max_effort: f64 },
    /// A spring toward `rest` (N/m or N·m/rad) with damping (N·s/m or N·m·s/rad).
    Spring {
        rest: f64,
        stiffness: f64,
        damping: f64,
    },
    /// Follows `multiplier · q_master + offset` (a mimic joint or a transmission), stiffly,
    /// with the effort capped at `max_effort`.
    Follow {
        master: usize,
        multiplier: f64,
        offset: f64,
        max_effort: f64,
        /// An underactuated joint (the transmission keeps closing it after its master is
        /// blocked): once squeezing, it is no longer position-coupled but driven by this
        /// signed torque or force (the master's effort times the multiplier) against its
        /// spring, so it wraps around the object until blocked.
        wrap: Option<Wrap>,
    },
    /// Held at its starting value.
    Hold,
    /// A flexure: a spring toward `rest` (N·m/rad) with damping (N·m·s/rad), stiffer by
    /// the backstop's stiffness below the backstop's angle and above `closed` (its links
    /// meet on the inside: the joint's upper limit). Moved only by what acts on its links
    /// (a cable, contacts, gravity).
    Flexure {
        rest: f64,
        stiffness: f64,
        damping: f64,
        backstop: Option<graspkit_gripper::Backstop>,
        closed: f64,
    },
}

impl JointDrive {
    /// The flexure drive of `joint`'s spring (None when it has none), with `damping`.
    pub fn flexure(joint: &graspkit_gripper::Joint, damping: f64) -> Option<JointDrive> {
        let s = joint.spring?;
        Some(JointDrive::Flexure {
            rest: s.rest,
            stiffness: s.stiffness,
            damping,
            backstop: s.backstop,
            closed: joint.upper,
        })
    }
}

/// How much stiffer a flexure's closing stop is than its backstop. Why: the links
/// meet face to face on the inside, and a hard-mode tension (10 N on FROG's 0.08 m lever)
/// drove a backstop-stiff stop 19° past its angle, where the cable's pentagon folds.
const CLOSED_STOP: f64 = 20.0;

/// A flexure's spring at joint value `q` as rapier's position motor takes it: (target,
/// stiffness). Past a stop the two springs act together, so the motor's target is their
/// weighted rest. Why a motor: its implicit
/// spring stays stable at a stop's stiffness on a gram-scale link, where an applied torque
/// would need a smaller step (and rapier's own limits give way under a steady load).
pub(crate) fn flexure_spring(
    rest: f64,
    stiffness: f64,
    backstop: Option<graspkit_gripper::Backstop>,
    closed: f64,
    q: f64,
) -> (f64, f64) {
    with_stop((rest, stiffness), backstop, closed, q)
}

/// A flexure's `spring` (target, stiffness) with the stop it is past at `q` acting
/// beside it (the motor's target their weighted rest).
pub(crate) fn with_stop(
    (rest, stiffness): (f64, f64),
    backstop: Option<graspkit_gripper::Backstop>,
    closed: f64,
    q: f64,
) -> (f64, f64) {
    let stop = match backstop {
        Some(b) if q < b.angle => Some((b.angle, b.stiffness)),
        Some(b) if q > closed => Some((closed, CLOSED_STOP * b.stiffness)),
        _ => None,
    };
    match stop {
        Some((at, kb)) => {
            let k = stiffness + kb;
            ((stiffness * rest + kb * at) / k, k)
        }
        None => (rest, stiffness),
    }
}

/// The motor of a flexure with stops at its joint value (`q()`): (target, stiffness,
/// damping); None for other drives and flexures without stops (their motor never changes).
pub(crate) fn flexure_motor(
    drive: &JointDrive,
    q: impl FnOnce() -> f64,
) -> Option<(f64, f64, f64)> {
    match *drive {
        JointDrive::Flexure {
            rest,
            stiffness,
            damping,
            backstop: backstop @ Some(_),
            closed,
        } => {
            let (target, k) = flexure_spring(rest, stiffness, backstop, closed, q());
            Some((target, k, damping))
        }
        _ => None,
    }
}

/// The rapier axis a joint moves along.
pub(crate) fn joint_axis(kind: JointKind) -> JointAxis {
    match kind {
        JointKind::Prismatic => JointAxis::LinX,
        _ => JointAxis::AngX,
    }
}

/// Gains of the stiff position motors that hold or follow (per unit of effort).
pub(crate) const FOLLOW_STIFFNESS: f64 = 2.0e4;
pub(crate) const FOLLOW_DAMPING: f64 = 2.0e2;
/// Damping of the velocity motors: the force needed to track the target is reached at a
/// speed error of max_effort / this, so blocked joints push with their full effort.
const VELOCITY_GAIN: f64 = 1.0e4;

pub(crate) fn set_drive(joint: &mut GenericJoint, kind: JointKind, drive: &JointDrive, q0: f64) {
    let axis = joint_axis(kind);
    joint.set_motor_model(axis, MotorModel::ForceBased);
    match *drive {
        JointDrive::Velocity { target, max_effort } => {
            joint.set_motor_velocity(axis, target, VELOCITY_GAIN * max_effort.max(1e-3));
            joint.set_motor_max_force(axis, max_effort);
        }
        JointDrive::Spring {
            rest,
            stiffness,
            damping,
        } => {
            joint.set_motor_position(axis, rest, stiffness, damping);
            joint.set_motor_max_force(axis, f64::MAX);
        }
        JointDrive::Follow { max_effort, .. } => {
            let k = max_effort.max(1e-3);
            joint.set_motor_position(axis, q0, FOLLOW_STIFFNESS * k, FOLLOW_DAMPING * k);
            joint.set_motor_max_force(axis, max_effort);
        }
        JointDrive::Flexure {
            rest,
            stiffness,
            damping,
            backstop,
            closed,
        } => {
            let (target, k) = flexure_spring(rest, stiffness, backstop, closed, q0);
            joint.set_motor_position(axis, target, k, damping);
            joint.set_motor_max_force(axis, f64::MAX);
        }
        JointDrive::Hold => {
            joint.set_motor_position(axis, q0, FOLLOW_STIFFNESS, FOLLOW_DAMPING);
            joint.set_motor_max_force(axis, f64::MAX);
        }
    }
}

/// The squeeze-phase drive of an underactuated joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrap {
    /// Signed effort toward closing, N·m or N (the joint's own spring resists it).
    pub effort: f64,
}
