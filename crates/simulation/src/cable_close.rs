//! A tendon-driven hand closing on an object (FROG's grasp, thesis §4.1.2): the spool
//! winds in at a set speed, the motor's tension capped at f(p) for cable position p, the
//! fingers moved only by the cable, their flexures, contacts and gravity. What comes out
//! is what the real gripper can measure (cable position and tension over time) plus what
//! only a simulation knows (which links touch, with what force).

use crate::SimError;
use crate::lift::Run;
use crate::object::SimObject;
use crate::tendon::{CableDrive, CableForce};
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
    /// Longest the spool winds, s (the close ends earlier once the motor has held its
    /// limit, within 10 %, with the spool still, within 1 mm, for [`SETTLE`] s: the grasp
    /// is made and nothing more happens).
    pub duration: f64,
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
    /// Viscoelastic flexures of this shape (None: linear springs).
    pub viscoelastic: Option<crate::viscoelastic::Viscoelastic>,
    /// Seconds the grasp is held after the close (the motor at its cap) before the
    /// contacts are read.
    pub hold: f64,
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
            limit: TensionLimit::Constant(10.0),
            with_object: true,
            gravity: true,
            flexure_damping: FLEXURE_DAMPING,
            cable_stiffness: crate::tendon::CABLE_STIFFNESS,
            cable_damping: crate::tendon::CABLE_DAMPING,
            viscoelastic: None,
            hold: 0.0,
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
    /// Cable the hand has taken in, m: the route's shortening L(q0) − L(q). What an
    /// inextensible cable's position would be; the spool's runs ahead of it by the
    /// simulated cable's stretch.
    pub excursion: f64,
}

/// What a cable close did.
#[derive(Clone, Debug)]
pub struct CableCloseOutcome {
    pub samples: Vec<CableSample>,
    /// The links touching the object at the end, with their normal force (N).
    pub contacts: Vec<(usize, f64)>,
    /// The same when the close ended, before the hold.
    pub closed_contacts: Vec<(usize, f64)>,
    /// Joint values at the end, rad.
    pub q: Vec<f64>,
    /// Steps simulated.
    pub steps: usize,
    /// Whether the close ended settled at the motor's limit (else at `duration`).
    pub settled: bool,
    pub trajectory: Option<crate::record::Trajectory>,
}

/// Flexure damping of cable closes, N·m·s/rad: about critical for a FROG finger's
/// proximal flexure and inertia (0.048 N·m/rad, 4.6·10⁻⁵ kg·m²).
pub const FLEXURE_DAMPING: f64 = 2.0e-3;

/// Every joint with a spring as a flexure (others held): how a tendon hand is driven.
pub fn flexure_drives(gripper: &Gripper, damping: f64) -> Vec<JointDrive> {
    gripper
        .joints()
        .iter()
        .map(|j| JointDrive::flexure(j, damping).unwrap_or(JointDrive::Hold))
        .collect()
}

/// A cable attached to a [`Run`]: its drive, the motor's cap, and what the close recorded.
#[derive(Clone, Debug)]
pub struct CableRun {
    pub drive: CableDrive,
    pub limit: TensionLimit,
    /// The tendon's own cap, N.
    max: f64,
    pub samples: Vec<CableSample>,
    sample_every: usize,
    steps: usize,
    /// Seconds the motor has held its limit with the spool still, and where it stood.
    held: f64,
    anchor: f64,
}

impl CableRun {
    /// Pulls for one step of `dt` s: the spool's new state and the forces on the links.
    pub(crate) fn pull(&mut self, world: &GraspWorld, dt: f64) -> Vec<CableForce> {
        let limit = self.limit.at(self.drive.position).min(self.max);
        let forces = self.drive.advance(world, dt, limit);
        self.steps += 1;
        if self.steps.is_multiple_of(self.sample_every) {
            self.samples.push(CableSample {
                time: self.steps as f64 * dt,
                position: self.drive.position,
                tension: self.drive.tension,
                hand_tension: self.drive.hand_tension,
                excursion: self.drive.excursion,
            });
        }
        // Still: near the limit and within 1 mm of where the spool stood when it got there.
        // Why so loose: a spool held at its limit follows the fingers' jitter, and on flat
        // faces pads stick and slip in a slow cycle (±0.4 mm and tension dips of 5.5 % over
        // 4 s, measured on a cube) that never ends but changes nothing.
        let d = &self.drive;
        if d.tension >= 0.9 * limit && (d.position - self.anchor).abs() < 1e-3 {
            self.held += dt;
        } else {
            self.held = 0.0;
            self.anchor = d.position;
        }
        forces
    }
}

impl Run {
    /// Attaches `tendon`'s cable, slack, the spool at 0 winding in at FROG's 3.1 rad/s,
    /// capped at `limit`.
    pub fn attach_cable(&mut self, tendon: &graspkit_gripper::Tendon, limit: TensionLimit) {
        let mut drive = CableDrive::new(tendon, &self.world);
        drive.speed = SPOOL_SPEED * tendon.spool_radius;
        self.cable = Some(CableRun {
            drive,
            limit,
            max: tendon.max_tension,
            samples: Vec::new(),
            sample_every: 4,
            steps: 0,
            held: 0.0,
            anchor: 0.0,
        });
    }

    /// Winds the cable in until the motor has held its limit for [`SETTLE`] s or `duration`
    /// s passed; true when it settled.
    pub fn close_cable(&mut self, gripper: &Gripper, duration: f64) -> bool {
        let dt = self.world.world.integration_parameters.dt;
        for _ in 0..(duration / dt).round() as usize {
            self.advance(gripper, self.X_WE0);
            if self.cable.as_ref().is_some_and(|c| c.held >= SETTLE) {
                return true;
            }
        }
        false
    }
}

/// How long the motor must hold its limit with the spool still for a close to end, s.
pub const SETTLE: f64 = 0.3;
/// FROG's spool speed, rad/s (the thesis: 3.1 rad/s in both modes).
pub const SPOOL_SPEED: f64 = 3.1;

/// Closes `gripper` (which must have a tendon) at `X_OG` on `object`, held fixed, from its
/// relaxed posture, gravity along −z of the object frame.
pub fn cable_close(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    options: &CableCloseOptions,
) -> Result<CableCloseOutcome, SimError> {
    let mut run = cable_run(gripper, object, X_OG, options)?;
    let settled = run.close_cable(gripper, options.duration);
    let closed_contacts = run.world.contacts();
    let dt = run.world.world.integration_parameters.dt;
    for _ in 0..(options.hold / dt).round() as usize {
        run.advance(gripper, run.X_WE0);
    }
    let cable = run.cable.take().expect("attached by cable_run");
    Ok(CableCloseOutcome {
        samples: cable.samples,
        contacts: run.world.contacts(),
        closed_contacts,
        q: run.world.joint_values(gripper),
        steps: cable.steps,
        settled,
        trajectory: run.trajectory.take(),
    })
}

/// The run a cable close starts from: the hand relaxed at `X_OG` (10 m away without an
/// object), the object fixed, the cable attached slack with `options`' spool and cap.
pub(crate) fn cable_run(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    options: &CableCloseOptions,
) -> Result<Run, SimError> {
    let tendon = gripper.tendon().ok_or_else(|| {
        SimError::Input(format!(
            "gripper '{}' has no tendon to pull",
            gripper.name()
        ))
    })?;
    let finite = [options.spool_speed, options.duration, options.hold];
    if !(finite.iter().all(|x| x.is_finite())
        && options.spool_speed > 0.0
        && (0.0..=MAX_DURATION).contains(&options.duration)
        && (0.0..=MAX_HOLD).contains(&options.hold))
    {
        return Err(SimError::Input(format!(
            "the spool speed must be positive, the duration within 0..{MAX_DURATION} s, the hold within 0..{MAX_HOLD} s"
        )));
    }
    let q0: Vec<f64> = gripper
        .joints()
        .iter()
        .map(|j| j.spring.map_or(0.0, |s| s.rest).clamp(j.lower, j.upper))
        .collect();
    // The open hand must start clear of the object (or of its finer shape, then used).
    let object = match options.with_object {
        true => crate::start::clear_start(gripper, object, X_OG, &q0, MAX_START_OVERLAP)
            .map_err(|depth| {
                SimError::Input(format!(
                    "the open hand overlaps the object by {:.1} mm at the start: place the palm further from it",
                    depth * 1e3
                ))
            })?,
        false => object,
    };
    let drives = flexure_drives(gripper, options.flexure_damping);
    // Without an object the hand closes 10 m away from it.
    let X_OG = if options.with_object {
        *X_OG
    } else {
        Pose::from_parts(X_OG.translation + Vec3::new(10.0, 0.0, 0.0), X_OG.rotation)
    };
    let mut world = GraspWorld::new(gripper, object, &X_OG, &q0, &drives, &options.settings);
    if let Some(model) = &options.viscoelastic {
        world.set_viscoelastic(model);
    }
    world.fix_object(true);
    world.set_gravity(options.gravity);
    let mut run = Run::new(world, gripper, options.record_every);
    run.attach_cable(tendon, options.limit.clone());
    if let Some(c) = run.cable.as_mut() {
        c.drive.speed = options.spool_speed * tendon.spool_radius;
        c.drive.stiffness = options.cable_stiffness;
        c.drive.damping = options.cable_damping;
        c.sample_every = options.sample_every.max(1);
    }
    Ok(run)
}

/// Longest close simulated, s: a minute of spooling winds 2 m of cable on FROG's spool.
pub const MAX_DURATION: f64 = 60.0;
/// How far the open hand may overlap the object at the start of a close, m (the lift
/// test's tolerance).
pub const MAX_START_OVERLAP: f64 = 1e-3;
/// Longest hold after a close, s (the thesis's relaxation test: 500 s).
pub const MAX_HOLD: f64 = 600.0;
