//! A planned grasp and how a planner closes a pre-grasp state into one.

use crate::PlanContext;
use graspkit_mechanics::{GraspContact, ObjectFrame, grasp_geometry_centred, quality_contacts};
use graspkit_quality::{epsilon_l1, gws_volume, primitive_wrenches};
use graspkit_spatial::Pose;

/// A grasp found by a planner.
#[derive(Clone, Debug, PartialEq)]
pub struct Grasp {
    /// Grasp frame G in the object frame O.
    pub X_OG: Pose,
    /// Joint values after closing (radians or metres), in the gripper's joint order.
    pub q: Vec<f64>,
    /// Joint values before closing (the pre-shape).
    pub pregrasp_q: Vec<f64>,
    /// In O, normals pointing into the object.
    pub contacts: Vec<GraspContact>,
    /// Ferrari–Canny L1 epsilon (force closure when > 0).
    pub epsilon: f64,
    /// Grasp wrench space volume: costly (a full 6-D hull), so computed only for the
    /// grasps a plan returns ([`Grasp::compute_volume`]).
    pub volume: Option<f64>,
    /// The planner's contact energy of the pre-grasp state, if it has one.
    pub energy: Option<f64>,
    pub planner: &'static str,
    pub seed: u64,
    /// Which restart (SA run, sample batch, surface vertex) found it.
    pub restart: u64,
}

impl PlanContext<'_> {
    /// Closes the hand from the collision-free pre-shape `q0` at `X_OG` (parallel jaws
    /// re-centred on the object, so the returned pose may differ by a few millimetres
    /// along the closing axis) and scores it. None unless the result touches the object
    /// without penetrating it or itself.
    pub fn close_and_score(
        &self,
        X_OG: &Pose,
        q0: &[f64],
        energy: Option<f64>,
        planner: &'static str,
        seed: u64,
        restart: u64,
    ) -> Option<Grasp> {
        let (X_OG, r) = grasp_geometry_centred(self.gripper, &self.object.query, X_OG, q0);
        if r.contacts.is_empty() || !r.collision.is_empty() || !r.self_collision.is_empty() {
            return None;
        }
        let epsilon = epsilon_l1(&wrenches(&r.contacts, &self.frame));
        Some(Grasp {
            X_OG,
            q: r.q,
            pregrasp_q: q0.to_vec(),
            contacts: r.contacts,
            epsilon,
            volume: None,
            energy,
            planner,
            seed,
            restart,
        })
    }
}

fn wrenches(contacts: &[GraspContact], frame: &ObjectFrame) -> Vec<graspkit_quality::Wrench> {
    primitive_wrenches(
        &quality_contacts(contacts, frame),
        frame.center,
        frame.model.torque_scale,
        frame.model.edges,
    )
}

impl Grasp {
    pub fn force_closure(&self) -> bool {
        self.epsilon > 0.0
    }

    /// Fills in [`Grasp::volume`] under the quality model `frame`.
    pub fn compute_volume(&mut self, frame: &ObjectFrame) {
        self.volume = Some(gws_volume(&wrenches(&self.contacts, frame)));
    }
}
