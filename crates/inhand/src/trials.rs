//! Repeated primitive runs from perturbed placements: the thesis's accuracy experiment
//! (§3.3.2, Fig. 3-9: five trials per object and primitive, open and closed loop).

use crate::control::{ControlSettings, LoopKind, PrimitiveRun, hold_recorded, run_primitive};
use crate::estimate::PoseSensor;
use crate::primitive::Primitive;
use graspkit_gripper::Gripper;
use graspkit_simulation::record::Trajectory;
use graspkit_simulation::{SimObject, SimSettings};
use graspkit_spatial::{Pose, Rotation, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What to run, from where.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrialSpec {
    pub primitive: Primitive,
    /// Metres (translation) or radians.
    pub amount: f64,
    pub mode: LoopKind,
    /// Grasp force, N: twice one finger's contact force, as the thesis defines it.
    pub grasp_force: f64,
    /// Gravity along +z of G (fingers down) while the primitive runs.
    pub gravity: bool,
    /// Placement perturbation: uniform within ± this along x and z of G, metres (y is
    /// the closing axis: the jaws take it up) …
    pub perturb_position: f64,
    /// … and a rotation of uniform angle within ± this about a random axis, radians.
    pub perturb_angle: f64,
    pub seed: u64,
    /// How the primitive runs.
    pub control: ControlSettings,
}

/// `X_OG` with trial `trial`'s placement error: the same `seed` and `trial` give the same
/// pose, whatever runs around it.
pub fn perturbed_grasp(X_OG: &Pose, spec: &TrialSpec, trial: u64) -> Pose {
    if trial == 0 && spec.perturb_position == 0.0 && spec.perturb_angle == 0.0 {
        return *X_OG;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed ^ trial.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut u = || 2.0 * rng.random::<f64>() - 1.0;
    let dp = Vec3::new(u(), 0.0, u()) * spec.perturb_position;
    let axis = Vec3::new(u(), u(), u()).normalize_or(Vec3::X);
    let angle = u() * spec.perturb_angle;
    *X_OG * Pose::from_parts(dp, Rotation::from_axis_angle(axis, angle))
}

/// Trial `trial`: hold the object at its perturbed grasp and run the primitive; with
/// `record_every`, the run recorded every that many steps.
pub fn run_trial(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    spec: &TrialSpec,
    trial: u64,
    settings: &SimSettings,
    record_every: Option<usize>,
) -> (PrimitiveRun, Option<Trajectory>) {
    let X = perturbed_grasp(X_OG, spec, trial);
    let mut run = hold_recorded(
        gripper,
        object,
        &X,
        spec.grasp_force / 2.0,
        spec.gravity,
        settings,
        record_every,
    );
    let r = run_primitive(
        &mut run,
        gripper,
        spec.primitive,
        spec.amount,
        spec.mode,
        &spec.control,
        &mut PoseSensor::exact(),
    );
    (r, run.trajectory)
}
