//! Belt pull-in (the Velvet Fingers paper, §III-A): from a fingertip grasp, the belts on
//! the phalanges drive the object toward the palm while the fingers keep squeezing, so the
//! grasp turns enveloping; the pull-out force (the steady pull away from the palm the hand
//! resists) is measured before and after.

use crate::lift::{Run, closing_drives, link_names, start_penetration};
use crate::object::SimObject;
use crate::record::Trajectory;
use crate::world::{GraspWorld, SimSettings};
use crate::{SimError, lift::held_in_hand};
use graspkit_gripper::Gripper;
use graspkit_spatial::Pose;

/// Settings of the pull-in experiment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PullInOptions {
    /// Belt surface speed, m/s.
    pub belt_speed: f64,
    /// How long the belts run, seconds.
    pub duration: f64,
    /// Force per jaw of prismatic joints, N (others use their effort limits).
    pub jaw_force: f64,
    /// The pull-out force ramps up at this rate, N/s ...
    pub pull_rate: f64,
    /// ... until the object has moved this far relative to the hand (metres) ...
    pub pull_slip: f64,
    /// ... or this force is reached, N.
    pub pull_max: f64,
    pub settings: SimSettings,
    pub record_every: Option<usize>,
}

impl Default for PullInOptions {
    fn default() -> Self {
        PullInOptions {
            belt_speed: 0.05,
            duration: 2.0,
            jaw_force: 40.0,
            pull_rate: 20.0,
            pull_slip: 0.005,
            pull_max: 200.0,
            settings: SimSettings::default(),
            record_every: None,
        }
    }
}

/// What the pull-in did.
#[derive(Clone, Debug)]
pub struct PullInOutcome {
    /// Links touching the object after closing (the fingertip grasp), with normal force, N.
    pub contacts_before: Vec<(String, f64)>,
    /// Links touching it after the belts ran.
    pub contacts_after: Vec<(String, f64)>,
    /// The pull away from the palm the grasp resisted, N, before and after pull-in
    /// (`pull_max` when it never let go).
    pub pull_out_before: f64,
    pub pull_out_after: f64,
    /// How far the belts moved the object toward the palm, metres.
    pub travel: f64,
    /// Joint values after closing and after pull-in.
    pub q_before: Vec<f64>,
    pub q_after: Vec<f64>,
    /// The pull-in run (closing and belts), when recorded.
    pub trajectory: Option<Trajectory>,
}

/// Closes `gripper` on `object` at `X_OG` (gravity off throughout) and, when `belts`,
/// runs the belts for `options.duration`.
fn closed_run(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    q0: &[f64],
    options: &PullInOptions,
    belts: bool,
) -> Run {
    let drives = closing_drives(gripper, options.jaw_force);
    let w = GraspWorld::new(gripper, object, X_OG, q0, &drives, &options.settings);
    let mut run = Run::new(w, gripper, options.record_every);
    run.close(gripper, 1.5, 0.2);
    run.world
        .set_contact_recycling(options.settings.contact_recycling);
    if belts {
        run.world.set_all_belt_speeds(options.belt_speed);
        let dt = options.settings.dt;
        for _ in 0..(options.duration / dt).ceil() as usize {
            run.advance(gripper, run.X_WE0);
        }
        run.world.set_all_belt_speeds(0.0);
        // Let the contacts settle with the belts stopped.
        for _ in 0..(0.2 / dt).ceil() as usize {
            run.advance(gripper, run.X_WE0);
        }
    }
    run
}

/// Pulls the object away from the palm (along −z of G) with a force ramping at
/// `pull_rate` until it has moved `pull_slip` relative to the hand; returns that force.
fn pull_out(run: &mut Run, gripper: &Gripper, options: &PullInOptions) -> f64 {
    let dt = options.settings.dt;
    let away = -(run.world.grasp_frame().rotation * graspkit_spatial::Vec3::Z);
    let X_HO_ref = held_in_hand(&run.world);
    let mut force = 0.0;
    while force < options.pull_max {
        force += options.pull_rate * dt;
        run.world.push_object(away * force);
        run.advance(gripper, run.X_WE0);
        let moved = (held_in_hand(&run.world).translation - X_HO_ref.translation).length();
        if moved > options.pull_slip {
            return force;
        }
    }
    options.pull_max
}

/// The pull-in experiment of `gripper` (which must have belts) on `object` from the
/// fingertip grasp at `X_OG` with joints `q0`.
pub fn pull_in(
    gripper: &Gripper,
    object: &SimObject,
    X_OG: &Pose,
    q0: &[f64],
    options: &PullInOptions,
) -> Result<PullInOutcome, SimError> {
    if gripper.active_surfaces().is_empty() {
        return Err(SimError::Input(format!(
            "{} has no belts (active surfaces) to pull in with",
            gripper.name()
        )));
    }
    let depth = start_penetration(gripper, object, X_OG, q0);
    if depth > 1e-3 {
        return Err(SimError::Input(format!(
            "the open hand penetrates the object by {:.1} mm at the start",
            depth * 1e3
        )));
    }
    // Before: close and pull. After: close, run the belts, pull. Both runs are the same
    // up to the end of closing (the simulation is deterministic).
    let mut before = closed_run(gripper, object, X_OG, q0, options, false);
    let contacts_before = before.world.contacts();
    if contacts_before.is_empty() {
        return Err(SimError::Input(
            "the hand closed on nothing at this pose".into(),
        ));
    }
    let q_before = before.world.joint_values(gripper);
    let palm = |r: &Run| {
        let X_GO = r.world.grasp_frame().inverse() * r.world.object_pose();
        X_GO.translation.z
    };
    let z_before = palm(&before);
    let pull_out_before = pull_out(&mut before, gripper, options);

    let mut after = closed_run(gripper, object, X_OG, q0, options, true);
    let contacts_after = after.world.contacts();
    let q_after = after.world.joint_values(gripper);
    // G's +z points from the palm toward the object, so moving in is a smaller z.
    let travel = z_before - palm(&after);
    let trajectory = after.trajectory.take();
    let pull_out_after = pull_out(&mut after, gripper, options);
    Ok(PullInOutcome {
        contacts_before: link_names(gripper, &contacts_before),
        contacts_after: link_names(gripper, &contacts_after),
        pull_out_before,
        pull_out_after,
        travel,
        q_before,
        q_after,
        trajectory,
    })
}
