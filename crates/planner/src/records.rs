//! Planned grasps as a grasp file (`graspkit.grasps/1`).

use crate::candidate::Grasp;
use crate::object::PlanObject;
use graspkit_grasp_file::{
    ContactRecord, FORMAT, GraspFile, GraspRecord, GripperInfo, ObjectInfo, PlannerRecord,
    QualityModelRecord, QualityRecord,
};
use graspkit_gripper::Gripper;
use graspkit_mechanics::ObjectFrame;
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};

/// The grasp file for `grasps` (already best first), ids 0, 1, … in that order. `mesh` and
/// `scale` are recorded as given.
pub fn grasp_file(
    object: &PlanObject,
    mesh: &str,
    scale: f64,
    gripper: &Gripper,
    frame: &ObjectFrame,
    grasps: &[Grasp],
) -> GraspFile {
    GraspFile {
        format: FORMAT.to_string(),
        object: ObjectInfo {
            name: object.name.clone(),
            mesh: mesh.to_string(),
            scale,
            center_of_mass: object.center_of_mass.into(),
        },
        gripper: GripperInfo {
            name: gripper.name().to_string(),
        },
        quality_model: Some(QualityModelRecord::from(&frame.model)),
        grasps: grasps
            .iter()
            .enumerate()
            .map(|(id, g)| record(id as u64, gripper, g))
            .collect(),
    }
}

/// The moving joints' values by name.
fn named_joints(gripper: &Gripper, q: &[f64]) -> std::collections::BTreeMap<String, f64> {
    gripper
        .joints()
        .iter()
        .zip(q)
        .filter(|(j, _)| j.kind != graspkit_gripper::JointKind::Fixed)
        .map(|(j, v)| (j.name.clone(), *v))
        .collect()
}

fn record(id: u64, gripper: &Gripper, g: &Grasp) -> GraspRecord {
    GraspRecord {
        id,
        pose: PoseJson {
            position: Xyz::from(g.X_OG.translation),
            orientation: QuatXyzw::from(g.X_OG.rotation),
        },
        joints: named_joints(gripper, &g.q),
        width: gripper.jaw_opening(&g.q),
        pregrasp_width: gripper.jaw_opening(&g.pregrasp_q),
        // A parallel jaw's pre-grasp is its width; other hands record the posture.
        pregrasp_joints: gripper
            .jaw_opening(&g.pregrasp_q)
            .is_none()
            .then(|| named_joints(gripper, &g.pregrasp_q)),
        quality: QualityRecord {
            epsilon: g.epsilon,
            // Plans fill the volume in for every grasp they return.
            volume: g.volume.unwrap_or(0.0),
            force_closure: g.force_closure(),
        },
        energy: g.energy,
        contacts: g
            .contacts
            .iter()
            .map(|c| ContactRecord {
                link: gripper.links()[c.link].name.clone(),
                point: c.point.into(),
                normal: c.normal.into(),
            })
            .collect(),
        planner: PlannerRecord {
            name: g.planner.to_string(),
            seed: g.seed,
            restart: g.restart,
        },
        lift: None,
    }
}
