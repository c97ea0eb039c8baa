//! The lift test: place the open hand at `X_OG`, close with bounded effort (gravity off,
//! or, in a pick from a surface, with the object resting on a table under gravity: the
//! gripper's [`ClosingMode`]), switch gravity on, lift, shake, hold; the grasp passes when
//! the object is still held and has slipped less than a threshold relative to the palm.

use crate::object::SimObject;
use crate::record::{Frame, Trajectory};
pub use crate::start::{clear_start, resting_height, start_penetration, support_penetration};
use crate::world::{GraspWorld, JointDrive, SimSettings, Wrap};
use graspkit_gripper::{ClosingMode, Gripper, JointKind};
use graspkit_spatial::{Pose, Rotation};
use graspkit_spatial::{PoseJson, Vec3};
use std::time::Instant;

/// How the wrist lifts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LiftProfile {
    /// Up by `height` metres in `duration` seconds along a minimum-jerk profile (peak
    /// acceleration 5.77 · height / duration²).
    Smooth { height: f64, duration: f64 },
    /// Up with constant `acceleration` (m/s²) for `duration` seconds (the friction-limit
    /// check: the object needs m (g + a) of friction).
    ConstantAcceleration { acceleration: f64, duration: f64 },
}

/// The shake after the lift: sinusoidal offsets along x and y of W and rotations about x
/// and y through the grasp frame's origin, ramped in over the first quarter second.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shake {
    /// Metres.
    pub amplitude: f64,
    /// Radians.
    pub angle: f64,
    /// Hz.
    pub frequency: f64,
    /// Seconds.
    pub duration: f64,
}

/// Settings of the lift test (the defaults are the protocol).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiftOptions {
    /// Force per jaw of a prismatic (parallel-jaw) gripper, newtons; other joints use
    /// their own effort limits.
    pub jaw_force: f64,
    /// Longest closing, seconds (closing ends earlier once the driven joints stop).
    pub close_time: f64,
    /// Gravity on, hand still, seconds.
    pub settle_time: f64,
    pub lift: LiftProfile,
    pub shake: Option<Shake>,
    pub hold_time: f64,
    /// Largest slip relative to the palm that still passes, metres.
    pub max_slip: f64,
    /// The open hand may overlap the object's collision shape by this much, metres.
    pub max_start_penetration: f64,
    pub settings: SimSettings,
    /// Record every n-th step (None: no recording).
    pub record_every: Option<usize>,
    /// How the hand closes (None: as the gripper's metadata says).
    pub closing_mode: Option<ClosingMode>,
}

impl Default for LiftOptions {
    fn default() -> Self {
        LiftOptions {
            jaw_force: 40.0,
            close_time: 1.0,
            settle_time: 0.25,
            lift: LiftProfile::Smooth {
                height: 0.1,
                duration: 1.0,
            },
            shake: Some(Shake {
                amplitude: 0.015,
                angle: 0.2,
                frequency: 2.0,
                duration: 2.0,
            }),
            hold_time: 0.5,
            max_slip: 0.02,
            max_start_penetration: 1e-3,
            settings: SimSettings::default(),
            record_every: None,
            closing_mode: None,
        }
    }
}

/// Why a grasp failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// The open hand overlaps the object by `depth` metres.
    PenetratesAtStart { depth: f64 },
    /// In a pick from a surface, the open hand starts `depth` metres inside the table
    /// (it would come from below or beside the object's foot).
    HandInSupport { depth: f64 },
    /// Closing ended with no link touching the object.
    ClosedOnNothing,
    /// Still held, but moved more than the allowed slip relative to the palm.
    Slipped,
    /// No longer held.
    Dropped,
}

impl Failure {
    pub fn as_str(&self) -> &'static str {
        match self {
            Failure::PenetratesAtStart { .. } => "penetrates at start",
            Failure::HandInSupport { .. } => "hand in the support",
            Failure::ClosedOnNothing => "closed on nothing",
            Failure::Slipped => "slipped",
            Failure::Dropped => "dropped",
        }
    }
}

/// The verdict on one grasp.
#[derive(Clone, Debug)]
pub struct LiftOutcome {
    pub success: bool,
    pub failure: Option<Failure>,
    /// How far the object moved relative to the palm from the end of closing, metres.
    pub slip: f64,
    /// Links touching the object after closing, with their normal force (N).
    pub contacts_closed: Vec<(String, f64)>,
    /// Links touching the object at the end.
    pub contacts_end: Vec<(String, f64)>,
    /// Joint values after closing (radians or metres).
    pub q_closed: Vec<f64>,
    /// Simulated seconds.
    pub simulated: f64,
    /// Wall-clock seconds.
    pub wall: f64,
    pub trajectory: Option<Trajectory>,
    /// How far the object's origin moved while the hand closed and squeezed, metres. With
    /// [`ClosingMode::Free`] (gravity off, the object free) the jaws close independently,
    /// so this is the push of the first jaw to arrive before the other; on a support the
    /// table's friction resists that push.
    pub closing_shift: f64,
    /// Convex parts of the collision shape simulated (1: the hull; more: the object's
    /// [`SimObject::fallback`], taken because the open hand overlapped the hull).
    pub collision_parts: usize,
}

/// Closing speed of driven prismatic joints (m/s) and revolute joints (rad/s).
const CLOSE_SPEED_PRISMATIC: f64 = 0.1;
const CLOSE_SPEED_REVOLUTE: f64 = 1.5;
/// Longest a tendon hand's cable close may take, s (FROG's smallest objects: 12 s).
const CABLE_CLOSE_TIME: f64 = 30.0;
/// Torque of a driven revolute joint without an effort limit, N·m (an assumption).
pub const DEFAULT_TORQUE: f64 = 2.0;

/// The drives that close `gripper`: joints with a closing velocity move toward closing at
/// a fixed speed and then squeeze with their effort (prismatic jaws at `jaw_force` each);
/// mimic joints of the master's kind that do not keep closing are copies of it (the other
/// jaw or finger) and are driven the same way, independently (a self-centring,
/// force-controlled hand); underactuated mimic joints follow their master until it is
/// blocked and are then driven by their transmission against their spring; passive joints
/// with a spring act as that spring; others hold.
pub fn closing_drives(gripper: &Gripper, jaw_force: f64) -> Vec<JointDrive> {
    let fastest = gripper
        .joints()
        .iter()
        .map(|j| j.closing_velocity.abs())
        .fold(0.0, f64::max)
        .max(1e-12);
    let speed = |kind: JointKind| match kind {
        JointKind::Prismatic => CLOSE_SPEED_PRISMATIC,
        _ => CLOSE_SPEED_REVOLUTE,
    };
    let effort = |j: &graspkit_gripper::Joint| match j.kind {
        JointKind::Prismatic => jaw_force,
        _ => j.effort.filter(|&e| e > 0.0).unwrap_or(DEFAULT_TORQUE),
    };
    gripper
        .joints()
        .iter()
        .map(|j| {
            if let Some(m) = j.mimic {
                let master = &gripper.joints()[m.joint];
                // A copy of the master (the other jaw or finger of a symmetric hand) is
                // driven like it, independently.
                if !j.keeps_closing && j.kind == master.kind {
                    let dir = (m.multiplier * master.closing_velocity).signum();
                    return JointDrive::Velocity {
                        target: dir * speed(j.kind) * master.closing_velocity.abs() / fastest,
                        max_effort: effort(j),
                    };
                }
                // An underactuated joint's transmission passes on the master's effort
                // times the multiplier.
                let wrap = j.keeps_closing.then(|| Wrap {
                    effort: (m.multiplier * master.closing_velocity).signum()
                        * m.multiplier.abs()
                        * effort(master),
                });
                return JointDrive::Follow {
                    master: m.joint,
                    multiplier: m.multiplier,
                    offset: m.offset,
                    max_effort: j.effort.filter(|&e| e > 0.0).unwrap_or(1e3),
                    wrap,
                };
            }
            if j.closing_velocity != 0.0 && j.kind != JointKind::Fixed {
                return JointDrive::Velocity {
                    target: speed(j.kind) * j.closing_velocity / fastest,
                    max_effort: effort(j),
                };
            }
            match j.spring {
                Some(s) => JointDrive::Spring {
                    rest: s.rest,
                    stiffness: s.stiffness,
                    damping: 0.02 * s.stiffness,
                },
                None => JointDrive::Hold,
            }
        })
        .collect()
}

fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The wrist's displacement and rotation (about the grasp frame's start origin) at time
/// `t` after gravity came on.
fn wrist_motion(o: &LiftOptions, t: f64) -> (Vec3, Rotation) {
    let t = (t - o.settle_time).max(0.0);
    let (lift_duration, lift_z) = match o.lift {
        LiftProfile::Smooth { height, duration } => {
            let s = (t / duration.max(1e-9)).min(1.0);
            (
                duration,
                height * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
            )
        }
        LiftProfile::ConstantAcceleration {
            acceleration,
            duration,
        } => {
            let s = t.min(duration);
            (
                duration,
                0.5 * acceleration * s * s + acceleration * duration * (t - s),
            )
        }
    };
    let mut d = Vec3::new(0.0, 0.0, lift_z);
    let mut r = Rotation::IDENTITY;
    if let Some(sh) = o.shake {
        let ts = t - lift_duration;
        if ts > 0.0 && ts <= sh.duration {
            let w = std::f64::consts::TAU * sh.frequency;
            let env = smoothstep(ts / 0.25) * smoothstep((sh.duration - ts) / 0.25);
            let (s, c) = (w * ts).sin_cos();
            d += Vec3::new(sh.amplitude * s, sh.amplitude * c, 0.0) * env;
            r = Rotation::from_axis_angle(Vec3::X, sh.angle * s * env)
                * Rotation::from_axis_angle(Vec3::Y, sh.angle * c * env);
        }
    }
    (d, r)
}

/// Total simulated time of the protocol after closing, seconds.
fn protocol_time(o: &LiftOptions) -> f64 {
    let lift = match o.lift {
        LiftProfile::Smooth { duration, .. } => duration,
        LiftProfile::ConstantAcceleration { duration, .. } => duration,
    };
    o.settle_time + lift + o.shake.map_or(0.0, |s| s.duration) + o.hold_time
}

pub(crate) fn link_names(g: &Gripper, c: &[(usize, f64)]) -> Vec<(String, f64)> {
    c.iter()
        .map(|&(l, f)| (g.links()[l].name.clone(), f))
        .collect()
}

/// A running simulation: the world, the clock and the recording.
pub struct Run {
    pub world: GraspWorld,
    /// Simulated seconds so far.
    pub t: f64,
    steps: usize,
    record_every: Option<usize>,
    pub trajectory: Option<Trajectory>,
    /// The palm's pose at the start, `X_WE0`.
    pub X_WE0: Pose,
    squeeze_contacts: Vec<(usize, f64)>,
    /// A tendon hand's cable, pulled every step once attached
    /// ([`Run::attach_cable`]).
    pub cable: Option<crate::cable_close::CableRun>,
}

impl Run {
    /// A run of `world` recording every `record_every`-th step.
    pub fn new(world: GraspWorld, gripper: &Gripper, record_every: Option<usize>) -> Run {
        let dt = world.world.integration_parameters.dt;
        let X_WE0 = world.link_pose(0);
        let mut run = Run {
            world,
            t: 0.0,
            steps: 0,
            record_every,
            trajectory: record_every.map(|every| Trajectory {
                dt: dt * every.max(1) as f64,
                links: gripper.links().iter().map(|l| l.name.clone()).collect(),
                frames: Vec::new(),
            }),
            X_WE0,
            squeeze_contacts: Vec::new(),
            cable: None,
        };
        run.record();
        run
    }

    fn record(&mut self) {
        if let (Some(tr), Some(every)) = (self.trajectory.as_mut(), self.record_every)
            && self.steps.is_multiple_of(every.max(1))
        {
            let w = &self.world;
            tr.frames.push(Frame {
                t: self.t,
                object: pose_json(&w.object_pose()),
                links: (0..w.links.len())
                    .map(|l| pose_json(&w.link_pose(l)))
                    .collect(),
            });
        }
    }

    /// One step with the palm commanded to `X_WE`.
    pub fn advance(&mut self, gripper: &Gripper, X_WE: Pose) {
        self.advance_with(gripper, X_WE, |_| {});
    }

    /// [`Run::advance`] with `loads` on the bodies ([`GraspWorld::step_with`]).
    pub fn advance_with(
        &mut self,
        gripper: &Gripper,
        X_WE: Pose,
        loads: impl FnOnce(&mut rapier3d_f64::prelude::PhysicsWorld),
    ) {
        self.world.move_palm(X_WE);
        let dt = self.world.world.integration_parameters.dt;
        let pulled = self.cable.as_mut().map(|c| c.pull(&self.world, dt));
        self.world.step_with(gripper, |w| {
            if let Some(forces) = &pulled {
                crate::tendon::CableDrive::apply(forces, w);
            }
            loads(w)
        });
        self.t += self.world.world.integration_parameters.dt;
        self.steps += 1;
        self.record();
    }

    /// Closes the hand with gravity off, the palm still: driven joints move at their
    /// closing speed until all have stopped (or `close_time` passed), then squeeze with
    /// their full effort for `squeeze_time` seconds.
    pub fn close(&mut self, gripper: &Gripper, close_time: f64, squeeze_time: f64) {
        let dt = self.world.world.integration_parameters.dt;
        let driven: Vec<usize> = self
            .world
            .drives
            .iter()
            .enumerate()
            .filter(|(_, d)| matches!(d, JointDrive::Velocity { .. }))
            .map(|(j, _)| j)
            .collect();
        if self.cable.is_some() {
            // A tendon hand closes by its cable: wind in until the motor holds its limit.
            self.close_cable(gripper, close_time.max(CABLE_CLOSE_TIME));
            return self.squeeze_and_measure(gripper, squeeze_time);
        }
        let mut still = 0;
        let mut q_prev = self.world.joint_values(gripper);
        for _ in 0..(close_time / dt).ceil() as usize {
            self.advance(gripper, self.X_WE0);
            let q = self.world.joint_values(gripper);
            // Stopped: under 1 µm or µrad per 1/240 s for 12 steps in a row.
            let moving = driven
                .iter()
                .any(|&j| (q[j] - q_prev[j]).abs() > 1e-6 * dt * 240.0);
            q_prev = q;
            still = if moving { 0 } else { still + 1 };
            if still >= 12 {
                break;
            }
        }
        self.world.squeeze();
        self.squeeze_and_measure(gripper, squeeze_time);
    }

    /// Squeezes for `squeeze_time` s and keeps the mean contact forces of its last steps.
    fn squeeze_and_measure(&mut self, gripper: &Gripper, squeeze_time: f64) {
        let dt = self.world.world.integration_parameters.dt;
        let steps = (squeeze_time / dt).ceil() as usize;
        // The contact forces of one step jitter by about a percent; average the last 12.
        let averaged = steps.min(12);
        let mut sum: Vec<(usize, f64)> = Vec::new();
        for k in 0..steps {
            self.advance(gripper, self.X_WE0);
            if k + averaged >= steps {
                for (l, f) in self.world.contacts() {
                    match sum.iter_mut().find(|e| e.0 == l) {
                        Some(e) => e.1 += f,
                        None => sum.push((l, f)),
                    }
                }
            }
        }
        sum.sort_by_key(|e| e.0);
        for e in &mut sum {
            e.1 /= averaged.max(1) as f64;
        }
        self.squeeze_contacts = sum;
    }

    /// The links touching the object over the end of the last squeeze, with their mean
    /// normal force (N).
    pub fn squeeze_contacts(&self) -> &[(usize, f64)] {
        &self.squeeze_contacts
    }
}

/// A tendon hand's cable on `run` in hard mode (the motor's largest tension through the
/// close and the lift). The object is held still while the cable closes (seconds, where a
/// free-floating object drifts away from the first touch): true when it must be let go
/// before the lift.
fn attach_tendon(run: &mut Run, gripper: &Gripper, on_support: bool) -> bool {
    let Some(t) = gripper.tendon() else {
        return false;
    };
    run.attach_cable(t, crate::cable_close::TensionLimit::Constant(t.max_tension));
    run.world.fix_object(!on_support);
    !on_support
}

/// Runs the lift test of `gripper` holding `object` at `X_OG`, starting from joints `q0`.
pub fn lift_test(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    q0: &[f64],
    options: &LiftOptions,
) -> LiftOutcome {
    let wall = Instant::now();
    let dt = options.settings.dt;
    let mut outcome = LiftOutcome {
        success: false,
        failure: None,
        slip: 0.0,
        contacts_closed: Vec::new(),
        contacts_end: Vec::new(),
        q_closed: q0.to_vec(),
        simulated: 0.0,
        wall: 0.0,
        trajectory: None,
        closing_shift: 0.0,
        collision_parts: object.parts,
    };
    let object = match clear_start(gripper, object, X_OG, q0, options.max_start_penetration) {
        Ok(o) => o,
        Err(depth) => {
            outcome.failure = Some(Failure::PenetratesAtStart { depth });
            outcome.wall = wall.elapsed().as_secs_f64();
            return outcome;
        }
    };
    outcome.collision_parts = object.parts;
    let on_support =
        options.closing_mode.unwrap_or(gripper.closing_mode()) == ClosingMode::OnSupport;
    let top = resting_height(object);
    if on_support {
        let depth = support_penetration(gripper, X_OG, q0, top);
        if depth > options.max_start_penetration {
            outcome.failure = Some(Failure::HandInSupport { depth });
            outcome.wall = wall.elapsed().as_secs_f64();
            return outcome;
        }
    }
    let drives = match gripper.tendon() {
        Some(_) => crate::cable_close::flexure_drives(gripper, crate::cable_close::FLEXURE_DAMPING),
        None => closing_drives(gripper, options.jaw_force),
    };
    let mut w = GraspWorld::new(gripper, object, X_OG, q0, &drives, &options.settings);
    if on_support {
        // The object stands on the table and feels its weight while the hand closes.
        w.add_support(top, options.settings.mu);
        w.set_gravity(true);
    }
    let mut run = Run::new(w, gripper, options.record_every);
    let cabled = attach_tendon(&mut run, gripper, on_support);
    run.close(gripper, options.close_time, 0.1);
    if cabled {
        run.world.fix_object(false);
    }
    outcome.closing_shift = run.world.object_pose().translation.length();
    outcome.q_closed = run.world.joint_values(gripper);
    let closed = run.squeeze_contacts().to_vec();
    outcome.contacts_closed = link_names(gripper, &closed);
    if closed.is_empty() {
        outcome.failure = Some(Failure::ClosedOnNothing);
        outcome.simulated = run.t;
        outcome.wall = wall.elapsed().as_secs_f64();
        outcome.trajectory = run.trajectory;
        return outcome;
    }

    // Gravity on; the object's pose in the hand now is the reference for slip.
    run.world.set_gravity(true);
    run.world.set_patch_torsion(options.settings.patch_torsion);
    run.world
        .set_contact_recycling(options.settings.contact_recycling);
    let X_HO_ref = held_in_hand(&run.world);
    let p_G0 = run.world.grasp_frame().translation;
    let steps = (protocol_time(options) / dt).ceil() as usize;
    let mut untouched = 0usize;
    let mut dropped = false;
    for k in 1..=steps {
        let (d, r) = wrist_motion(options, k as f64 * dt);
        let T = Pose::from_translation(p_G0 + d)
            * Pose::from_rotation(r)
            * Pose::from_translation(-p_G0);
        run.advance(gripper, T * run.X_WE0);
        // Held means touching the hand; 0.1 s without any touch, or the object 5 cm from
        // where the hand held it, is a drop (and ends the test early).
        untouched = if run.world.contacts().is_empty() {
            untouched + 1
        } else {
            0
        };
        let X_HO = held_in_hand(&run.world);
        outcome.slip = (X_HO.translation - X_HO_ref.translation).length();
        if untouched as f64 * dt > 0.1 || outcome.slip > 0.05 {
            dropped = true;
            break;
        }
    }
    outcome.contacts_end = link_names(gripper, &run.world.contacts());
    outcome.simulated = run.t;
    outcome.failure = if dropped {
        Some(Failure::Dropped)
    } else if outcome.slip >= options.max_slip {
        Some(Failure::Slipped)
    } else {
        None
    };
    outcome.success = outcome.failure.is_none();
    outcome.wall = wall.elapsed().as_secs_f64();
    outcome.trajectory = run.trajectory;
    outcome
}

/// The object's pose relative to the hand: in the palm's orientation, about the mean
/// position of the finger links. Independent force-controlled jaws may drift together
/// along their closing axis with the object between them; that is no slip, so the
/// reference moves with the fingers.
pub(crate) fn held_in_hand(w: &GraspWorld) -> Pose {
    let n = w.links.len();
    let mid = if n > 1 {
        (1..n).map(|l| w.link_pose(l).translation).sum::<Vec3>() / (n - 1) as f64
    } else {
        w.link_pose(0).translation
    };
    let X_WH = Pose::from_parts(mid, w.grasp_frame().rotation);
    X_WH.inverse() * w.object_pose()
}

fn pose_json(p: &Pose) -> PoseJson {
    PoseJson {
        position: p.translation.into(),
        orientation: p.rotation.into(),
    }
}

/// Lift tests of many grasps `(X_OG, q0)` on the current rayon pool (the caller's, or
/// the global one). Each test is its own world, so the verdicts do not depend on the
/// thread count.
pub fn lift_tests(
    gripper: &Gripper,
    object: &SimObject,
    grasps: &[(Pose, Vec<f64>)],
    options: &LiftOptions,
) -> Vec<LiftOutcome> {
    use rayon::prelude::*;
    grasps
        .par_iter()
        .map(|(X_OG, q0)| lift_test(gripper, object, X_OG, q0, options))
        .collect()
}
