//! The holding-force test of a tendon hand (FROG, thesis §4.2.1): the cable closes on the
//! object held still, then a tension tester pulls the object out along the approach axis
//! at a constant speed while the motor keeps its tension cap; the force the load train
//! carries is recorded against the object's travel until the object leaves the hand or
//! the force passes a limit.
//!
//! The tester is modelled as the thesis's Instron is used: the object rides on a
//! prismatic guide along the approach axis (its other motions held by the fixture), its
//! weight carried by the fixture, and is pulled through a stiff spring–damper (the load
//! train) whose far end, the crosshead, moves at the set speed. The force reported is the
//! load train's. Frames: W is the object frame at the start, as in [`crate::world`]; the
//! pull runs along the grasp frame's +z (from the palm through the object). SI units.

use crate::SimError;
use crate::cable_close::{CableCloseOptions, cable_run};
use crate::object::SimObject;
use graspkit_gripper::Gripper;
use graspkit_spatial::{Pose, Rotation, Vec3};
use rapier3d_f64::prelude::*;

/// Options of a holding-force test.
#[derive(Clone, Debug)]
pub struct HoldingOptions {
    /// The close before the pull (its `limit` stays the motor's cap during the pull).
    pub close: CableCloseOptions,
    /// Crosshead speed, m/s (the thesis: 1 mm/s).
    pub speed: f64,
    /// The test ends once the force passes this, N (the thesis: 250 N).
    pub max_force: f64,
    /// The test ends once the crosshead has travelled this far, m.
    pub max_extension: f64,
    /// The load train's stiffness, N/m.
    pub train_stiffness: f64,
    /// The mass the load train pulls besides the object (fixture and stem), kg.
    pub fixture_mass: f64,
    /// A sample every this much crosshead travel, m (each the mean over its interval).
    pub sample_spacing: f64,
}

impl Default for HoldingOptions {
    fn default() -> Self {
        HoldingOptions {
            close: CableCloseOptions::default(),
            speed: 1.0e-3,
            max_force: 250.0,
            max_extension: 0.25,
            train_stiffness: TRAIN_STIFFNESS,
            fixture_mass: FIXTURE_MASS,
            sample_spacing: 2.5e-4,
        }
    }
}

/// The load train's stiffness, N/m. Why this soft (an Instron's is ≈ 10⁶): the spring's
/// force is explicit, and with [`FIXTURE_MASS`] it rings at 200 rad/s, well inside what a
/// 1/600 s step integrates; the object's travel is what is reported, so the train's
/// stretch (12.5 mm at 250 N) changes when the object moves, not the curve.
pub const TRAIN_STIFFNESS: f64 = 2.0e4;
/// The fixture's mass, kg (a stem and a clamp).
pub const FIXTURE_MASS: f64 = 0.5;
/// The object has left the hand once no link has touched it for this long, s.
const LEFT_AFTER: f64 = 0.25;

/// One sample of the pull.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct HoldingSample {
    /// s since the pull began.
    pub time: f64,
    /// The object's travel along the pull, m.
    pub extension: f64,
    /// The load train's force, N (positive: the hand resists the pull), the mean over the
    /// sample's interval.
    pub force: f64,
    /// The spool's tension, N.
    pub tension: f64,
    /// Links touching the object at the sample.
    pub links: usize,
    /// Sum of their normal forces at the sample, N.
    pub grip: f64,
}

/// Why a pull ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HoldingEnd {
    /// The object left the hand (no link touched it for a quarter second).
    Left,
    /// The force passed the limit.
    ForceLimit,
    /// The crosshead reached its longest travel with the object still held.
    Extension,
}

/// What a holding-force test did.
#[derive(Clone, Debug)]
pub struct HoldingOutcome {
    /// Whether the close settled at the motor's cap (else it ran out of time).
    pub settled: bool,
    /// The links touching the object before the pull, with their normal force (N).
    pub grasp_contacts: Vec<(usize, f64)>,
    pub samples: Vec<HoldingSample>,
    /// The largest force (N) and the extension it was seen at (m).
    pub peak: f64,
    pub peak_at: f64,
    pub end: HoldingEnd,
    /// Steps simulated, close and pull.
    pub steps: usize,
    pub trajectory: Option<crate::record::Trajectory>,
}

/// Closes `gripper`'s cable on `object` at `X_OG` as [`crate::cable_close::cable_close`]
/// does, then pulls the object out along +z of G (see the module's text).
pub fn holding_test(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    options: &HoldingOptions,
) -> Result<HoldingOutcome, SimError> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    let o = options;
    let valid = [o.speed, o.max_force, o.max_extension, o.sample_spacing]
        .into_iter()
        .all(positive)
        && positive(o.train_stiffness)
        && o.fixture_mass.is_finite()
        && o.fixture_mass >= 0.0;
    if !valid {
        return Err(SimError::Input(
            "the pull's speed, force limit, travel, sample spacing and load train must be positive"
                .into(),
        ));
    }
    if o.max_extension / o.speed > MAX_PULL {
        return Err(SimError::Input(format!(
            "a pull of {:.3e} m at {:.3e} m/s takes longer than {MAX_PULL} s",
            o.max_extension, o.speed
        )));
    }
    let mut run = cable_run(gripper, object, X_OG, &o.close)?;
    let settled = run.close_cable(gripper, o.close.duration);
    let grasp_contacts = run.world.contacts();
    let dt = run.world.world.integration_parameters.dt;
    let d = run.world.grasp_frame().rotation * Vec3::Z;
    mount_on_tester(&mut run.world, object, d, o.fixture_mass);
    let start = run.world.object_pose().translation;
    let m = object.mass + o.fixture_mass;
    let damping = 2.0 * 0.5 * (o.train_stiffness * m).sqrt();
    let per_sample = ((o.sample_spacing / o.speed) / dt).round().max(1.0) as usize;
    let (mut samples, mut sum, mut free) = (Vec::new(), 0.0, 0.0);
    let mut end = HoldingEnd::Extension;
    let steps = (o.max_extension / o.speed / dt).ceil() as usize;
    for k in 1..=steps {
        let t = k as f64 * dt;
        let (x, v) = {
            let b = &run.world.world.bodies[run.world.object];
            ((b.translation() - start).dot(d), b.linvel().dot(d))
        };
        let force = o.train_stiffness * (o.speed * t - x) + damping * (o.speed - v);
        let body = run.world.object;
        run.advance_with(gripper, run.X_WE0, |w| {
            if let Some(b) = w.bodies.get_mut(body) {
                b.reset_forces(true);
                b.add_force(d * force, true);
            }
        });
        sum += force;
        let contacts = run.world.contacts();
        let touching = contacts.iter().filter(|c| c.1 > 0.0).count();
        free = if touching == 0 { free + dt } else { 0.0 };
        if k % per_sample == 0 {
            samples.push(HoldingSample {
                time: t,
                extension: x,
                force: sum / per_sample as f64,
                tension: run.cable.as_ref().map_or(0.0, |c| c.drive.tension),
                links: touching,
                grip: contacts.iter().map(|c| c.1).sum(),
            });
            sum = 0.0;
            if samples.last().is_some_and(|s| s.force > o.max_force) {
                end = HoldingEnd::ForceLimit;
                break;
            }
        }
        if free >= LEFT_AFTER {
            end = HoldingEnd::Left;
            break;
        }
    }
    let (peak, peak_at) = samples
        .iter()
        .map(|s| (s.force, s.extension))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    Ok(HoldingOutcome {
        settled,
        grasp_contacts,
        samples,
        peak,
        peak_at,
        end,
        steps: (run.t / dt).round() as usize,
        trajectory: run.trajectory.take(),
    })
}

/// Longest pull simulated, s (the thesis's slowest: 250 mm at 1 mm/s).
pub const MAX_PULL: f64 = 300.0;

/// Frees the object onto the tester: dynamic, weightless (the fixture carries it), with
/// the fixture's mass, and guided along `d` (W) by a prismatic joint to the still palm.
fn mount_on_tester(world: &mut crate::world::GraspWorld, object: &SimObject, d: Vec3, extra: f64) {
    world.fix_object(false);
    let X_WO = world.object_pose();
    let X_WP = world.link_pose(0);
    let m = object.mass + extra;
    if let Some(b) = world.world.bodies.get_mut(world.object) {
        b.set_gravity_scale(0.0, true);
        b.set_additional_mass_properties(
            MassProperties::with_inertia_matrix(
                object.center_of_mass,
                m,
                object.inertia * (m / object.mass.max(1e-9)),
            ),
            true,
        );
    }
    // The guide's frame: at the object's origin, its x axis along the pull.
    let X_WJ = Pose::from_parts(X_WO.translation, Rotation::from_rotation_arc(Vec3::X, d));
    let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_PRISMATIC_AXES)
        .local_frame1(X_WP.inverse() * X_WJ)
        .local_frame2(X_WO.inverse() * X_WJ)
        .contacts_enabled(true)
        .build();
    let palm = world.links[0];
    world
        .world
        .impulse_joints
        .insert(palm, world.object, joint, true);
}
