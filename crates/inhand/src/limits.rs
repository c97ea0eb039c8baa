//! The force and torques the primitives exert on a clamped object (thesis §3.3.1,
//! Fig. 3-8), and what they imply for the objects BOP can move.
//!
//! The thesis closes the fingers on a clamped 6.35 mm plate (translation force along z,
//! pitch torque about x) and on a clamped 19.05 mm cylinder (roll torque about y), drives
//! the belts, and reads a force/torque sensor: about 18 N, 0.14 N·m and 0.16 N·m at a
//! 40 N grasp force, linear in grasp force. Here the object is a fixed body and the
//! reading is the sum of the hand's contact forces on it. The belts slip on a clamped
//! object, so each belt pushes with its sliding friction μ N: translation μ F (F the grasp
//! force, twice one finger's contact force), pitch μ (F/2) t on a plate t thick (the two
//! fingers' opposite pushes form a couple over t), roll μ (F/2) · 2 r̄ with r̄ the mean
//! distance of a belt's contact from the closing axis.

use crate::control::{belt_geometry, contact_frame, hold};
use crate::primitive::{Primitive, belt_speeds};
use graspkit_geometry::{Mesh, shapes};
use graspkit_gripper::Gripper;
use graspkit_simulation::{SimObject, SimSettings};
use graspkit_spatial::{Pose, Rotation, Vec3};
use serde::Serialize;

/// One reading of a primitive on a clamped object.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ClampedReading {
    /// N (twice one finger's contact force).
    pub grasp_force: f64,
    /// The primitive's component: N along z for translation, N·m about x (pitch) or y
    /// (roll) of the contact frame; the mean of the two belt directions' magnitudes.
    pub value: f64,
}

/// The primitive's force or torque on `object` clamped at `X_OG`, at `grasp_force`: the
/// hand closes on the object (free, gravity off), the object is fixed, the belts run the
/// primitive's pattern one way and then the other (10 mm/s on the fastest) for 0.3 s
/// each, and the wrench is averaged over each run's last 0.1 s.
pub fn clamped_reading(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    primitive: Primitive,
    grasp_force: f64,
    settings: &SimSettings,
) -> ClampedReading {
    let mut run = hold(gripper, object, X_OG, grasp_force / 2.0, false, settings);
    run.world.fix_object(true);
    let X_GC = contact_frame(&run.world);
    let mut pattern = belt_speeds(&belt_geometry(&run.world, gripper, &X_GC), primitive.unit());
    let top = pattern.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    pattern.iter_mut().for_each(|s| *s *= 0.01 / top.max(1e-12));
    let dt = settings.dt;
    let mut sum = 0.0;
    for direction in [1.0, -1.0] {
        for (i, s) in pattern.iter().enumerate() {
            run.world.set_belt_speed(i, s * direction);
        }
        let steps = (0.3 / dt).round() as usize;
        let averaged = (0.1 / dt).round() as usize;
        let mut mean = 0.0;
        for k in 0..steps {
            let X = run.X_WE0;
            run.advance(gripper, X);
            if k + averaged >= steps {
                let X_WC = run.world.grasp_frame() * X_GC;
                let (f_W, t_W) = run.world.object_wrench(X_WC.translation);
                let R_CW = X_WC.rotation.inverse();
                let (f, t) = (R_CW * f_W, R_CW * t_W);
                mean += match primitive {
                    Primitive::Translate => f.z,
                    Primitive::Pitch => t.x,
                    Primitive::Roll => t.y,
                } / averaged as f64;
            }
        }
        sum += mean * direction;
    }
    ClampedReading {
        grasp_force,
        value: (sum / 2.0).abs(),
    }
}

/// The least-squares line `value = slope · force + intercept` through `readings` and its
/// coefficient of determination R².
pub fn linear_fit(readings: &[ClampedReading]) -> (f64, f64, f64) {
    let n = readings.len() as f64;
    let mx = readings.iter().map(|r| r.grasp_force).sum::<f64>() / n;
    let my = readings.iter().map(|r| r.value).sum::<f64>() / n;
    let sxx: f64 = readings.iter().map(|r| (r.grasp_force - mx).powi(2)).sum();
    let sxy: f64 = readings
        .iter()
        .map(|r| (r.grasp_force - mx) * (r.value - my))
        .sum();
    let syy: f64 = readings.iter().map(|r| (r.value - my).powi(2)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let r2 = if syy > 0.0 {
        sxy * sxy / (sxx * syy)
    } else {
        1.0
    };
    (slope, intercept, r2)
}

/// The thesis's readings at a 40 N grasp force (Fig. 3-8): translation N, pitch N·m,
/// roll N·m.
pub fn thesis_at_40n(primitive: Primitive) -> f64 {
    match primitive {
        Primitive::Translate => 18.0,
        Primitive::Pitch => 0.14,
        Primitive::Roll => 0.16,
    }
}

/// The clamped test objects of §3.3.1 and their grasps `X_OG`: a 60 × 60 mm plate
/// 6.35 mm thick across the closing axis for translation and pitch, a 19.05 mm cylinder
/// 30 mm long along the closing axis for roll (its end faces against the belts; the
/// thesis mounts it along its sensor's z, which we read as its closing axis).
pub fn test_object(primitive: Primitive) -> (Mesh, Pose) {
    match primitive {
        Primitive::Roll => (
            shapes::cylinder(0.019_05 / 2.0, 0.03, 48),
            Pose::from_rotation(Rotation::from_axis_angle(
                Vec3::X,
                std::f64::consts::FRAC_PI_2,
            )),
        ),
        _ => (
            shapes::cuboid(Vec3::new(0.06, 0.006_35, 0.06)),
            Pose::IDENTITY,
        ),
    }
}

/// Whether one primitive can move an object: the force or torque the belts exert on it
/// clamped at this grasp against the worst-case load of the object's weight.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PrimitiveCapability {
    pub primitive: Primitive,
    /// [`clamped_reading`] at this grasp: N for translation, N·m for the rotations.
    pub available: f64,
    /// The weight m g (translation) or its largest moment m g d about the rotation axis
    /// through the contacts' midpoint (d from the centre of mass), same units.
    pub required: f64,
    /// The effective lever of the available torque, `available / (μ F / 2)`, metres (the
    /// couple's arm for pitch; for roll twice the belts' mean lever); 0 for translation.
    pub lever: f64,
    pub feasible: bool,
}

/// What BOP's primitives can move at this grasp: the clamped reading of each primitive
/// on the object itself against its weight's load, its centre of mass placed where a
/// hold at `X_OG` (gravity off) puts it relative to the contacts.
pub fn capability(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    grasp_force: f64,
    settings: &SimSettings,
) -> Vec<PrimitiveCapability> {
    let run = hold(gripper, object, X_OG, grasp_force / 2.0, false, settings);
    let X_GC = contact_frame(&run.world);
    let X_CO = X_GC.inverse() * crate::control::grasp_now(&run.world);
    let p_C = X_CO * object.center_of_mass;
    let fingers: std::collections::BTreeSet<usize> =
        run.world.contacts().iter().map(|c| c.0).collect();
    let weight = object.mass * 9.80665;
    let per_lever = settings.mu * grasp_force / 2.0;
    Primitive::ALL
        .into_iter()
        .map(|primitive| {
            let available =
                clamped_reading(gripper, object, X_OG, primitive, grasp_force, settings).value;
            let (required, lever) = match primitive {
                Primitive::Translate => (weight, 0.0),
                Primitive::Pitch => (weight * p_C.y.hypot(p_C.z), available / per_lever),
                Primitive::Roll => (weight * p_C.x.hypot(p_C.z), available / per_lever),
            };
            PrimitiveCapability {
                primitive,
                available,
                required,
                lever,
                feasible: fingers.len() >= 2 && available > required,
            }
        })
        .collect()
}
