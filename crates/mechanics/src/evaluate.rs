//! Evaluating one grasp: pose the gripper, optionally close it, extract contacts, score.

use crate::close::close;
use crate::contacts::{ContactOptions, GraspContact, extract_contacts};
use graspkit_geometry::{MeshQuery, OrientedBox};
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::model::Gripper;
use graspkit_quality::{Contact, GraspQuality, QualityModel, evaluate};
use graspkit_spatial::Pose;
use graspkit_spatial::Vec3;
use parry3d_f64::query;

/// What the object is to the quality metric: the torque reference and the model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectFrame {
    /// Torque reference (centre of mass) in O, metres.
    pub center: Vec3,
    pub model: QualityModel,
}

/// The result of [`evaluate_grasp`].
#[derive(Clone, Debug, PartialEq)]
pub struct GraspEvaluation {
    /// Final joint values.
    pub q: Vec<f64>,
    pub contacts: Vec<GraspContact>,
    pub quality: GraspQuality,
    /// Links penetrating the object by more than 0.1 mm at the end (for a closed grasp:
    /// those that were already overlapping at the pre-shape).
    pub collision: Vec<usize>,
    /// Pairs of non-adjacent links of the hand overlapping each other at the end.
    pub self_collision: Vec<(usize, usize)>,
}

/// Penetration deeper than this (metres) counts as collision, not contact.
pub const PENETRATION_TOLERANCE: f64 = 1e-4;

/// The geometric part of [`GraspEvaluation`]: everything but the quality.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspGeometry {
    pub q: Vec<f64>,
    pub contacts: Vec<GraspContact>,
    pub collision: Vec<usize>,
    pub self_collision: Vec<(usize, usize)>,
}

/// Poses the gripper at `X_OG` with joint values `q0`; if `close_hand`, closes it first.
/// Contacts are those of links touching the object; quality is the foundation's epsilon.
pub fn evaluate_grasp(
    gripper: &Gripper,
    object: &MeshQuery,
    frame: &ObjectFrame,
    X_OG: &Pose,
    q0: &[f64],
    close_hand: bool,
) -> GraspEvaluation {
    let g = grasp_geometry(gripper, object, X_OG, q0, close_hand);
    let quality = contacts_quality(&g.contacts, frame);
    GraspEvaluation {
        q: g.q,
        contacts: g.contacts,
        quality,
        collision: g.collision,
        self_collision: g.self_collision,
    }
}

/// Closes (if `close_hand`) and extracts contacts, without scoring: for callers that
/// score in their own way (planners skip the costly wrench-space volume).
pub fn grasp_geometry(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q0: &[f64],
    close_hand: bool,
) -> GraspGeometry {
    let options = ContactOptions::default();
    let (q, touching, known) = if close_hand {
        let c = close(gripper, X_OG, q0, object);
        (c.q, c.touching, c.touches)
    } else {
        let mut q = q0.to_vec();
        gripper.clamp(&mut q);
        let touching = touching_links(gripper, X_OG, &q, object, options.touch_tolerance);
        (q, touching, vec![])
    };
    finish_geometry(gripper, object, X_OG, q, touching, known)
}

fn finish_geometry(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q: Vec<f64>,
    touching: Vec<usize>,
    known: Vec<GraspContact>,
) -> GraspGeometry {
    let options = ContactOptions::default();
    let contacts = extract_contacts(gripper, X_OG, &q, &touching, &known, object, &options);
    let collision = penetrating_links(gripper, X_OG, &q, object);
    let self_collision = crate::collision::self_collisions(gripper, &q);
    GraspGeometry {
        q,
        contacts,
        collision,
        self_collision,
    }
}

/// Like [`grasp_geometry`] with closing, for parallel jaws re-centred on the object first
/// ([`crate::close::close_centred`]); returns the grasp frame it ended at.
pub fn grasp_geometry_centred(
    gripper: &Gripper,
    object: &MeshQuery,
    X_OG: &Pose,
    q0: &[f64],
) -> (Pose, GraspGeometry) {
    let (pose, c) = crate::close::close_centred(gripper, X_OG, q0, object);
    (
        pose,
        finish_geometry(gripper, object, &pose, c.q, c.touching, c.touches),
    )
}

/// The contacts as quality-metric contacts (friction `frame.model.mu`).
pub fn quality_contacts(contacts: &[GraspContact], frame: &ObjectFrame) -> Vec<Contact> {
    contacts
        .iter()
        .map(|c| Contact::new(c.point, c.normal, frame.model.mu))
        .collect()
}

/// Epsilon, force closure, volume and rank of the contacts under `frame`.
pub fn contacts_quality(contacts: &[GraspContact], frame: &ObjectFrame) -> GraspQuality {
    evaluate(
        &quality_contacts(contacts, frame),
        frame.center,
        frame.model.torque_scale,
        frame.model.edges,
    )
}

/// Links within `tolerance` of the object (touching or overlapping).
pub fn touching_links(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
    tolerance: f64,
) -> Vec<usize> {
    links_with_shape(gripper, X_OG, q, |c, X_OS| {
        query::distance(X_OS, c.shape.as_ref(), &Pose::IDENTITY, object.shape())
            .is_ok_and(|d| d.distance <= tolerance)
    })
}

/// Links penetrating the object deeper than [`PENETRATION_TOLERANCE`] (or, for a closed
/// object, with a shape centre inside it).
pub fn penetrating_links(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
) -> Vec<usize> {
    let tol = PENETRATION_TOLERANCE;
    links_with_shape(gripper, X_OG, q, |c, X_OS| {
        let deep = match c.shape.as_cuboid() {
            // A box is in deeper than the tolerance when the surface crosses the box
            // shrunk by it: the same test as collision, at a fraction of the cost of
            // parry's penetration query on a mesh.
            Some(b) if b.half_extents.min_element() > tol => {
                object.box_touches_surface(&OrientedBox {
                    X_OB: *X_OS,
                    half: b.half_extents - Vec3::splat(tol),
                })
            }
            _ => query::contact(X_OS, c.shape.as_ref(), &Pose::IDENTITY, object.shape(), 0.0)
                .ok()
                .flatten()
                .is_some_and(|k| k.dist < -tol),
        };
        deep || (object.is_closed() && object.contains(X_OS.translation).unwrap_or(false))
    })
}

/// Links of the gripper at `X_OG` with joints `q` having a collision shape for which
/// `hit(shape, X_OS)` holds, `X_OS` being the shape's pose in O.
fn links_with_shape(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    hit: impl Fn(&graspkit_gripper::model::Collision, &Pose) -> bool,
) -> Vec<usize> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    (0..gripper.links().len())
        .filter(|&l| {
            gripper.links()[l]
                .collision
                .iter()
                .any(|c| hit(c, &(poses[l] * c.X_LS)))
        })
        .collect()
}
