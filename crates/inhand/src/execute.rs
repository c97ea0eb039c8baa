//! Running a grasp-to-grasp plan in the physics simulator (issue 15, item 5): the object
//! held at the plan's start, each step run by its primitive in closed loop, the grasp
//! compared with the plan's after every step.

use crate::control::{ControlSettings, LoopKind, grasp_now, hold_recorded, run_primitive};
use crate::estimate::PoseSensor;
use crate::metric::grasp_distance;
use crate::model::HeldObject;
use crate::plan::InHandPlan;
use crate::primitive::Primitive;
use graspkit_gripper::Gripper;
use graspkit_simulation::record::Trajectory;
use graspkit_simulation::{SimObject, SimSettings};
use serde::Serialize;

/// One step run in physics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepRun {
    pub primitive: Primitive,
    pub amount: f64,
    /// The controller ended within its thresholds.
    pub finished: bool,
    /// Distance of the grasp reached from the plan's, metres (10 cm ≡ π rad).
    pub error: f64,
}

/// A plan run in physics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Execution {
    pub steps: Vec<StepRun>,
    /// Distance of the last grasp from the plan's goal, metres.
    pub error: f64,
    /// Both fingers touch the object at the end.
    pub held: bool,
    /// Simulated seconds.
    pub seconds: f64,
}

/// Runs `plan` on `object` held by `gripper` with `jaw_force` per finger, gravity along
/// the approach. Grasps are compared centred between the jaws (`object.settle`), as the
/// plan's are.
pub fn execute(
    gripper: &Gripper,
    body: &SimObject,
    model: &HeldObject,
    plan: &InHandPlan,
    jaw_force: f64,
    settings: &SimSettings,
) -> Execution {
    execute_recorded(gripper, body, model, plan, jaw_force, settings, None).0
}

/// [`execute`], recording the run (closing, settling, every step) every `record_every`-th
/// simulation step.
pub fn execute_recorded(
    gripper: &Gripper,
    body: &SimObject,
    model: &HeldObject,
    plan: &InHandPlan,
    jaw_force: f64,
    settings: &SimSettings,
    record_every: Option<usize>,
) -> (Execution, Option<Trajectory>) {
    let control = ControlSettings::default();
    let mut run = hold_recorded(
        gripper,
        body,
        &plan.start.inverse(),
        jaw_force,
        true,
        settings,
        record_every,
    );
    let t0 = run.t;
    let centred = |run: &graspkit_simulation::lift::Run| {
        let X = grasp_now(&run.world);
        model.settle(&X).unwrap_or(X)
    };
    let mut steps = Vec::new();
    for s in &plan.steps {
        let r = run_primitive(
            &mut run,
            gripper,
            s.primitive,
            s.amount,
            LoopKind::Closed,
            &control,
            &mut PoseSensor::exact(),
        );
        steps.push(StepRun {
            primitive: s.primitive,
            amount: s.amount,
            finished: r.finished,
            error: grasp_distance(&centred(&run), &s.X_GO),
        });
    }
    let fingers: std::collections::BTreeSet<usize> =
        run.world.contacts().iter().map(|c| c.0).collect();
    let execution = Execution {
        steps,
        error: grasp_distance(&centred(&run), &plan.goal),
        held: fingers.len() >= 2,
        seconds: run.t - t0,
    };
    (execution, run.trajectory.take())
}
