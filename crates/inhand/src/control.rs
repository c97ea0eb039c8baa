//! Running a primitive on a held object in the physics simulator, open loop (belt travel
//! only) or closed loop (proportional controllers on the estimated change, thesis
//! §3.1.3), and the grasp it starts from.

use crate::estimate::{Change, Estimator, PoseSensor};
use crate::metric::grasp_distance;
use crate::primitive::{BeltContact, InHandTwist, Primitive, belt_speeds};
use graspkit_gripper::Gripper;
use graspkit_simulation::lift::{Run, closing_drives};
use graspkit_simulation::{GraspWorld, SimObject, SimSettings};
use graspkit_spatial::{Pose, Rotation, Vec3};
use serde::Serialize;

/// Open loop: each belt runs the travel the start geometry predicts, then stops. Closed
/// loop: the controllers steer the belts from the pose sensor until every active error is
/// under its threshold or the timeout passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LoopKind {
    Open,
    Closed,
}

/// How primitives run. Gains and thresholds are ours (the thesis gives none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlSettings {
    /// Fastest belt, m/s (an assumption: the N20 1030:1 motor's speed is not published).
    pub max_belt_speed: f64,
    /// Proportional gains, 1/s: twist = gain · error.
    pub gain_z: f64,
    pub gain_angle: f64,
    /// The closed loop ends when every active error is under these, metres and radians.
    pub threshold_z: f64,
    pub threshold_angle: f64,
    /// Control period, seconds (the thesis's motion capture: ~100 Hz).
    pub period: f64,
    /// Longest run, seconds (closed loop also stops at 1 s plus three times the run's
    /// time at full belt speed).
    pub timeout: f64,
    /// Seconds with the belts stopped after the run before the end pose is read.
    pub settle: f64,
}

impl Default for ControlSettings {
    fn default() -> Self {
        ControlSettings {
            max_belt_speed: 0.02,
            gain_z: 3.0,
            gain_angle: 3.0,
            threshold_z: 1e-3,
            threshold_angle: 0.03,
            period: 0.01,
            timeout: 12.0,
            settle: 0.2,
        }
    }
}

/// One control tick of a run.
#[derive(Clone, Debug, Serialize)]
pub struct Tick {
    /// Seconds since the primitive began.
    pub t: f64,
    pub change: Change,
    /// Commanded belt speeds, m/s, in the gripper's active-surface order.
    pub belts: Vec<f64>,
}

/// What a primitive did.
#[derive(Clone, Debug, Serialize)]
pub struct PrimitiveRun {
    pub primitive: Primitive,
    pub mode: LoopKind,
    /// Commanded amount, metres or radians.
    pub target: f64,
    /// Closed loop: every error under its threshold before the timeout. Open loop: every
    /// belt ran its travel.
    pub finished: bool,
    /// Seconds the belts ran.
    pub duration: f64,
    /// The true change at the end (the estimator on the exact pose).
    pub change: Change,
    #[serde(serialize_with = "pose_json")]
    pub X_GO_start: Pose,
    /// The contact frame C the primitive moves the object in (see [`contact_frame`]).
    #[serde(serialize_with = "pose_json")]
    pub X_GC: Pose,
    /// The start moved by the commanded amount (about C's origin for rotations).
    #[serde(serialize_with = "pose_json")]
    pub X_GO_expected: Pose,
    #[serde(serialize_with = "pose_json")]
    pub X_GO_end: Pose,
    /// [`grasp_distance`] from the expected to the end grasp, metres (10 cm ≡ π rad).
    pub error: f64,
    /// Both fingers still touch the object at the end.
    pub held: bool,
    pub ticks: Vec<Tick>,
}

pub(crate) fn pose_json<S: serde::Serializer>(p: &Pose, s: S) -> Result<S::Ok, S::Error> {
    graspkit_spatial::PoseJson::from(p).serialize(s)
}

/// The object held at `X_OG`: the hand closes with `jaw_force` per finger, the patch
/// torsion and gravity come on (along +z of G when `gravity`: the fingers point down),
/// and the grasp settles for 0.3 s.
pub fn hold(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    jaw_force: f64,
    gravity: bool,
    settings: &SimSettings,
) -> Run {
    hold_recorded(gripper, object, X_OG, jaw_force, gravity, settings, None)
}

/// [`hold`], recording every `record_every`-th step from the start (the run's
/// `trajectory`).
pub fn hold_recorded(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    jaw_force: f64,
    gravity: bool,
    settings: &SimSettings,
    record_every: Option<usize>,
) -> Run {
    let drives = closing_drives(gripper, jaw_force);
    let q0 = gripper.open_posture();
    let w = GraspWorld::new(gripper, object, X_OG, &q0, &drives, settings);
    let mut run = Run::new(w, gripper, record_every);
    run.close(gripper, 1.5, 0.1);
    run.world.set_patch_torsion(settings.patch_torsion);
    run.world.set_contact_recycling(settings.contact_recycling);
    if gravity {
        let down_W = run.world.grasp_frame().rotation * Vec3::Z;
        run.world.world.gravity = down_W * 9.80665;
    }
    settle(&mut run, gripper, 0.3);
    run
}

fn settle(run: &mut Run, gripper: &Gripper, seconds: f64) {
    let dt = run.world.world.integration_parameters.dt;
    for _ in 0..(seconds / dt).ceil() as usize {
        let X = run.X_WE0;
        run.advance(gripper, X);
    }
}

/// The grasp now: the object's pose in G.
pub fn grasp_now(world: &GraspWorld) -> Pose {
    world.grasp_frame().inverse() * world.object_pose()
}

/// `X_GC`: G moved to the midpoint between the fingers' contacts (the mean belt contact
/// of each touching link), the centre the primitives turn the object about. The thesis
/// puts G there (§3.1.1); graspkit's G is the hand's, and independent jaws close with the
/// object off it by millimetres. G itself when fewer than two links touch.
pub fn contact_frame(world: &GraspWorld) -> Pose {
    let X_GW = world.grasp_frame().inverse();
    let mut per_link: Vec<(usize, Vec3, f64)> = Vec::new();
    for (b, p) in world.belts().iter().zip(world.belt_contacts()) {
        let Some(p_W) = p else { continue };
        match per_link.iter_mut().find(|e| e.0 == b.link) {
            Some(e) => {
                e.1 += p_W;
                e.2 += 1.0;
            }
            None => per_link.push((b.link, p_W, 1.0)),
        }
    }
    if per_link.len() < 2 {
        return Pose::IDENTITY;
    }
    let n = per_link.len() as f64;
    let mid_W = per_link.iter().map(|e| e.1 / e.2).sum::<Vec3>() / n;
    Pose::from_translation(X_GW * mid_W)
}

/// Each belt's contact (or, not touching, its surface centre) and drive, in the frame C
/// at `X_GC`.
pub fn belt_geometry(world: &GraspWorld, gripper: &Gripper, X_GC: &Pose) -> Vec<BeltContact> {
    let X_CW = X_GC.inverse() * world.grasp_frame().inverse();
    let touching = world.belt_contacts();
    world
        .belts()
        .iter()
        .zip(touching)
        .zip(gripper.active_surfaces())
        .map(|((b, p_W), a)| {
            let X_WL = world.link_pose(b.link);
            let p_W = p_W.unwrap_or_else(|| X_WL * a.p_L);
            BeltContact {
                p_G: X_CW * p_W,
                drive_G: X_CW.rotation * b.drive_W(&X_WL),
            }
        })
        .collect()
}

/// The start grasp moved by `amount` of `primitive` (about G's origin for rotations).
pub fn expected(X_GO0: &Pose, primitive: Primitive, amount: f64) -> Pose {
    let motion = match primitive {
        Primitive::Translate => Pose::from_translation(Vec3::Z * amount),
        Primitive::Pitch => Pose::from_rotation(Rotation::from_axis_angle(Vec3::X, amount)),
        Primitive::Roll => Pose::from_rotation(Rotation::from_axis_angle(Vec3::Y, amount)),
    };
    motion * *X_GO0
}

/// Scales `speeds` down so that none exceeds `max` (keeping the pattern).
fn saturate(speeds: &mut [f64], max: f64) {
    let top = speeds.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    if top > max {
        speeds.iter_mut().for_each(|s| *s *= max / top);
    }
}

fn command(run: &mut Run, speeds: &[f64]) {
    for (i, &s) in speeds.iter().enumerate() {
        run.world.set_belt_speed(i, s);
    }
}

/// The errors of the active controllers (commanded one and the regulated ones held at
/// zero change): translation runs all three, a rotation runs itself and z (§3.1.3).
fn errors(primitive: Primitive, target: f64, c: &Change) -> InHandTwist {
    match primitive {
        Primitive::Translate => InHandTwist::new(target - c.z, -c.pitch, -c.roll),
        Primitive::Pitch => InHandTwist::new(-c.z, target - c.pitch, 0.0),
        Primitive::Roll => InHandTwist::new(-c.z, 0.0, target - c.roll),
    }
}

/// Runs `primitive` by `target` (metres or radians) on the object `run` holds.
pub fn run_primitive(
    run: &mut Run,
    gripper: &Gripper,
    primitive: Primitive,
    target: f64,
    mode: LoopKind,
    control: &ControlSettings,
    sensor: &mut PoseSensor,
) -> PrimitiveRun {
    let X_GO0 = grasp_now(&run.world);
    let X_GC = contact_frame(&run.world);
    let t0 = run.t;
    let mut ctx = Ctx {
        run,
        gripper,
        primitive,
        target,
        control,
        X_GC,
        truth: Estimator::new(X_GC.inverse() * X_GO0),
        ticks: Vec::new(),
    };
    let finished = match mode {
        LoopKind::Open => ctx.open_loop(),
        LoopKind::Closed => ctx.closed_loop(sensor),
    };
    let Ctx {
        run,
        mut truth,
        ticks,
        ..
    } = ctx;
    let duration = run.t - t0;
    command(run, &vec![0.0; run.world.belts().len()]);
    settle(run, gripper, control.settle);
    let X_GO_end = grasp_now(&run.world);
    let X_GO_expected = X_GC * expected(&(X_GC.inverse() * X_GO0), primitive, target);
    let fingers: std::collections::BTreeSet<usize> =
        run.world.contacts().iter().map(|c| c.0).collect();
    PrimitiveRun {
        primitive,
        mode,
        target,
        finished,
        duration,
        change: truth.update(&(X_GC.inverse() * X_GO_end)),
        X_GO_start: X_GO0,
        X_GC,
        X_GO_expected,
        X_GO_end,
        error: grasp_distance(&X_GO_expected, &X_GO_end),
        held: fingers.len() >= 2,
        ticks,
    }
}

/// A primitive being run.
struct Ctx<'a> {
    run: &'a mut Run,
    gripper: &'a Gripper,
    primitive: Primitive,
    target: f64,
    control: &'a ControlSettings,
    /// The frame the primitive turns about, in G.
    X_GC: Pose,
    /// The exact change, tracked every tick (the report's, not the controller's).
    truth: Estimator,
    ticks: Vec<Tick>,
}

impl Ctx<'_> {
    /// The object's pose in C now.
    fn grasp(&self) -> Pose {
        self.X_GC.inverse() * grasp_now(&self.run.world)
    }

    /// Steps for one control period; records the tick.
    fn period(&mut self, t0: f64, speeds: &[f64]) {
        command(self.run, speeds);
        let dt = self.run.world.world.integration_parameters.dt;
        let steps = (self.control.period / dt).round().max(1.0) as usize;
        for _ in 0..steps {
            let X = self.run.X_WE0;
            self.run.advance(self.gripper, X);
        }
        let change = self.truth.update(&self.grasp());
        self.ticks.push(Tick {
            t: self.run.t - t0,
            change,
            belts: self.run.world.belts().iter().map(|b| b.command).collect(),
        });
    }

    /// Each belt runs the travel the start geometry predicts at the fastest pattern the
    /// speed limit allows, then stops (belt position control, no pose feedback).
    fn open_loop(&mut self) -> bool {
        let geometry = belt_geometry(&self.run.world, self.gripper, &self.X_GC);
        let mut speeds = belt_speeds(&geometry, self.primitive.unit());
        let top = speeds.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        if top == 0.0 || self.target == 0.0 {
            return true;
        }
        // The rate (m/s or rad/s) at which the fastest belt runs at the limit.
        let rate = self.control.max_belt_speed / top * self.target.signum();
        let time = self.target / rate;
        speeds.iter_mut().for_each(|s| *s *= rate);
        let travel: Vec<f64> = speeds.iter().map(|s| s * time).collect();
        let start: Vec<f64> = self.run.world.belts().iter().map(|b| b.travel).collect();
        let t0 = self.run.t;
        while self.run.t - t0 < self.control.timeout {
            let mut now = speeds.clone();
            for (i, b) in self.run.world.belts().iter().enumerate() {
                if (b.travel - start[i]).abs() >= travel[i].abs() {
                    now[i] = 0.0;
                }
            }
            if now.iter().all(|&s| s == 0.0) {
                return true;
            }
            self.period(t0, &now);
        }
        false
    }

    /// Proportional control of the active directions on the sensor's estimate; belt
    /// speeds from the present contact geometry, scaled under the limit.
    fn closed_loop(&mut self, sensor: &mut PoseSensor) -> bool {
        let c = self.control;
        let mut estimate = Estimator::new(sensor.read(&self.grasp()));
        let t0 = self.run.t;
        // The timeout: the settings' bound, or 1 s plus three times the primitive's time
        // at full belt speed when that is shorter (a 0.2 rad step gives up in seconds,
        // not after 12).
        let unit = belt_speeds(
            &belt_geometry(&self.run.world, self.gripper, &self.X_GC),
            self.primitive.unit(),
        );
        let top = unit.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        let nominal = if top > 0.0 {
            self.target.abs() * top / c.max_belt_speed
        } else {
            c.timeout
        };
        let timeout = c.timeout.min(1.0 + 3.0 * nominal);
        while self.run.t - t0 < timeout {
            let change = estimate.update(&sensor.read(&self.grasp()));
            let e = errors(self.primitive, self.target, &change);
            let done = e.vz.abs() < c.threshold_z
                && e.wx.abs() < c.threshold_angle
                && e.wy.abs() < c.threshold_angle;
            if done {
                return true;
            }
            let twist = InHandTwist::new(e.vz * c.gain_z, e.wx * c.gain_angle, e.wy * c.gain_angle);
            let geometry = belt_geometry(&self.run.world, self.gripper, &self.X_GC);
            let mut speeds = belt_speeds(&geometry, twist);
            saturate(&mut speeds, c.max_belt_speed);
            self.period(t0, &speeds);
        }
        false
    }
}
