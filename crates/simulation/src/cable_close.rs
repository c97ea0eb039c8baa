//! A tendon-driven hand closing on an object (FROG's grasp, thesis §4.1.2): the spool
//! winds in at a set speed, the motor's tension capped at f(p) for cable position p, the
//! fingers moved only by the cable, their flexures, contacts and gravity. What comes out
//! is what the real gripper can measure (cable position and tension over time) plus what
//! only a simulation knows (which links touch, with what force).

use crate::SimError;
use crate::lift::Run;
use crate::object::SimObject;
use crate::tendon::CableDrive;
use crate::world::{GraspWorld, JointDrive, SimSettings};
use graspkit_gripper::Gripper;
use graspkit_spatial::{Pose, Vec3};

/// How the motor's tension is capped along the cable position.
#[derive(Clone, Debug, PartialEq)]
pub enum TensionLimit {
    /// f(p) = this, N (FROG's hard mode, 10 N).
    Constant(f64),
    /// f(p) = the table's tension at p (linear between its points, held past its ends)
    /// plus `offset` N (soft mode: f_nc(p) + c + ε).
    Table {
        position: Vec<f64>,
        tension: Vec<f64>,
        offset: f64,
    },
}

impl TensionLimit {
    /// f(p), N.
    pub fn at(&self, p: f64) -> f64 {
        match self {
            TensionLimit::Constant(f) => *f,
            TensionLimit::Table {
                position,
                tension,
                offset,
            } => interpolate(position, tension, p) + offset,
        }
    }
}

/// Linear interpolation in a table sorted by `x`, held constant past its ends.
pub fn interpolate(x: &[f64], y: &[f64], at: f64) -> f64 {
    match x.iter().position(|&v| v > at) {
        _ if x.is_empty() => 0.0,
        Some(0) => y[0],
        None => y[y.len() - 1],
        Some(i) => {
            let t = (at - x[i - 1]) / (x[i] - x[i - 1]);
            y[i - 1] + t * (y[i] - y[i - 1])
        }
    }
}

/// Options of a cable close.
#[derive(Clone, Debug)]
pub struct CableCloseOptions {
    /// Spool speed, rad/s (the thesis: 3.1 rad/s in both modes).
    pub spool_speed: f64,
    /// Longest the spool winds, s.
    pub duration: f64,
    /// The close ends once the motor has been at its limit, the spool still, this long
    /// (s): the grasp is made and nothing more happens.
    pub settle: f64,
    pub limit: TensionLimit,
    /// Whether the object is there at all (false: a contact-free close, for calibration).
    pub with_object: bool,
    /// Gravity along −z of the object frame (false: none).
    pub gravity: bool,
    /// Flexure damping, N·m·s/rad.
    pub flexure_damping: f64,
    /// The cable's stiffness (N/m) and damping (N·s/m) between spool and hand.
    pub cable_stiffness: f64,
    pub cable_damping: f64,
    /// A sample every this many steps.
    pub sample_every: usize,
    /// Record the bodies' poses every this many steps (None: no trajectory).
    pub record_every: Option<usize>,
    pub settings: SimSettings,
}

impl CableCloseOptions {
    /// The simulator's settings for cable closes: 600 Hz, impulse joints with four
    /// solver iterations. Why, measured on contact-free closes of FROG (gravity off)
    /// against the quasi-static balance of every flexure (spring torque = hand tension ×
    /// the route's moment arm): within 3 % here and 2 % at 960 Hz; at 480 Hz the explicit
    /// cable force chatters, with fewer iterations the joints give (up to 16 % off with
    /// one), and reduced-coordinate (multibody) joints resist 27 % more than their springs
    /// at any step.
    pub fn fast_settings() -> SimSettings {
        SimSettings {
            dt: 1.0 / 600.0,
            ..SimSettings::default()
        }
    }
}

impl Default for CableCloseOptions {
    fn default() -> Self {
        CableCloseOptions {
            spool_speed: 3.1,
            duration: 12.0,
            settle: 0.3,
            limit: TensionLimit::Constant(10.0),
            with_object: true,
            gravity: true,
            flexure_damping: 2.0e-3,
            cable_stiffness: crate::tendon::CABLE_STIFFNESS,
            cable_damping: crate::tendon::CABLE_DAMPING,
            sample_every: 4,
            record_every: None,
            settings: CableCloseOptions::fast_settings(),
        }
    }
}

/// One sample of the actuator's state.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CableSample {
    /// s.
    pub time: f64,
    /// Cable wound in, m.
    pub position: f64,
    /// Tension at the spool, N.
    pub tension: f64,
    /// Tension at the hand, N.
    pub hand_tension: f64,
}

/// What a cable close did.
#[derive(Clone, Debug)]
pub struct CableCloseOutcome {
    pub samples: Vec<CableSample>,
    /// The links touching the object at the end, with their normal force (N).
    pub contacts: Vec<(usize, f64)>,
    /// Joint values at the end, rad.
    pub q: Vec<f64>,
    /// Steps simulated.
    pub steps: usize,
    /// Whether the close ended settled at the motor's limit (else at `duration`).
    pub settled: bool,
    pub trajectory: Option<crate::record::Trajectory>,
}

/// Closes `gripper` (which must have a tendon) at `X_OG` on `object`, held fixed, from its
/// relaxed posture, gravity along −z of the object frame.
pub fn cable_close(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    options: &CableCloseOptions,
) -> Result<CableCloseOutcome, SimError> {
    let tendon = gripper.tendon().ok_or_else(|| {
        SimError::Input(format!(
            "gripper '{}' has no tendon to pull",
            gripper.name()
        ))
    })?;
    let finite = [options.spool_speed, options.duration, options.settle];
    if !(finite.iter().all(|x| x.is_finite())
        && options.duration >= 0.0
        && options.duration <= MAX_DURATION)
    {
        return Err(SimError::Input(format!(
            "spool speed, duration and settle time must be finite, the duration within 0..{MAX_DURATION} s"
        )));
    }
    let q0: Vec<f64> = gripper
        .joints()
        .iter()
        .map(|j| j.spring.map_or(0.0, |s| s.rest).clamp(j.lower, j.upper))
        .collect();
    let drives: Vec<JointDrive> = gripper
        .joints()
        .iter()
        .map(|j| JointDrive::flexure(j, options.flexure_damping).unwrap_or(JointDrive::Hold))
        .collect();
    // Without an object the hand closes 10 m away from it.
    let X_OG = if options.with_object {
        *X_OG
    } else {
        Pose::from_parts(X_OG.translation + Vec3::new(10.0, 0.0, 0.0), X_OG.rotation)
    };
    let mut world = GraspWorld::new(gripper, object, &X_OG, &q0, &drives, &options.settings);
    world.fix_object();
    world.set_gravity(options.gravity);
    let mut cable = CableDrive::new(tendon, &world);
    cable.speed = options.spool_speed * tendon.spool_radius;
    cable.stiffness = options.cable_stiffness;
    cable.damping = options.cable_damping;
    let dt = options.settings.dt;
    let mut run = Run::new(world, gripper, options.record_every);
    let X_WE = run.X_WE0;
    let every = options.sample_every.max(1);
    let (mut steps, mut held, mut anchor) = (0usize, 0.0, 0.0);
    let mut samples = Vec::new();
    let settled = loop {
        if steps as f64 * dt >= options.duration {
            break false;
        }
        let limit = options.limit.at(cable.position).min(tendon.max_tension);
        cable.advance(&run.world, dt, limit);
        let forces = cable.forces(&run.world);
        let links = run.world.links.clone();
        run.advance_with(gripper, X_WE, |w| CableDrive::apply(&forces, &links, w));
        steps += 1;
        if steps % every == 0 {
            samples.push(CableSample {
                time: steps as f64 * dt,
                position: cable.position,
                tension: cable.tension,
                hand_tension: cable.hand_tension,
            });
        }
        // Still: at the limit and within 0.1 mm of where the spool stood when it got there
        // (a spool held at its limit follows the fingers' µm jitter).
        let at_limit = cable.tension >= 0.99 * limit && (cable.position - anchor).abs() < 1e-4;
        if !at_limit {
            held = 0.0;
            anchor = cable.position;
        } else {
            held += dt;
        }
        if held >= options.settle {
            break true;
        }
    };
    Ok(CableCloseOutcome {
        samples,
        contacts: run.world.contacts(),
        q: run.world.joint_values(gripper),
        steps,
        settled,
        trajectory: run.trajectory.take(),
    })
}

/// Longest close simulated, s: a minute of spooling winds 2 m of cable on FROG's spool.
pub const MAX_DURATION: f64 = 60.0;
