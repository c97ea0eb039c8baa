//! Gripper-vs-object collision (parry3d-f64).

use crate::kinematics::link_poses_in_object;
use crate::model::Gripper;
use graspkit_geometry::{MeshQuery, OrientedBox};
use parry3d_f64::bounding_volume::BoundingVolume;
use parry3d_f64::math::Pose;
use parry3d_f64::query;

/// Links of the gripper at `X_OG` with joint values `q` that overlap the object. A cheap
/// AABB test against the object's box skips most shapes (the broad phase); the narrow
/// phase is parry's shape–mesh intersection test plus, for closed objects, a containment
/// test of the shape's centre (parry's test only looks at surfaces, so a shape entirely
/// inside the object would otherwise pass as free).
pub fn colliding_links(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    object: &MeshQuery,
) -> Vec<usize> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    (0..gripper.links.len())
        .filter(|&l| link_collides(gripper, l, &poses[l], object))
        .collect()
}

/// Whether link `l` at `X_OL` overlaps the object.
pub fn link_collides(gripper: &Gripper, l: usize, X_OL: &Pose, object: &MeshQuery) -> bool {
    let object_aabb = object.shape().local_aabb();
    gripper.links[l].collision.iter().any(|c| {
        let X_OS = *X_OL * c.X_LS;
        let aabb = c.shape.compute_aabb(&X_OS);
        if !aabb.intersects(&object_aabb) {
            return false;
        }
        let surface = match c.shape.as_cuboid() {
            // Boxes (pads, phalanges, palms) take the oriented-box path: far cheaper near
            // finely tessellated objects than parry's general composite test.
            Some(cuboid) => object.box_touches_surface(&OrientedBox {
                X_OB: X_OS,
                half: cuboid.half_extents,
            }),
            None => {
                query::intersection_test(&X_OS, c.shape.as_ref(), &Pose::IDENTITY, object.shape())
                    .is_ok_and(|i| i.intersecting)
            }
        };
        if surface {
            return true;
        }
        // No surface crossing: the shape is either outside or entirely inside, and it can
        // only be inside if its box is (which skips the costly point query most of the time).
        object.is_closed()
            && object_aabb.contains(&aabb)
            && object.contains(X_OS.translation).unwrap_or(false)
    })
}

/// Smallest distance (metres) between any link of the gripper and the object; 0 when they
/// touch or overlap.
pub fn min_distance(gripper: &Gripper, X_OG: &Pose, q: &[f64], object: &MeshQuery) -> f64 {
    let poses = link_poses_in_object(gripper, X_OG, q);
    let mut best = f64::INFINITY;
    for (l, link) in gripper.links.iter().enumerate() {
        if link_collides(gripper, l, &poses[l], object) {
            return 0.0;
        }
        for c in &link.collision {
            let X_OS = poses[l] * c.X_LS;
            if let Ok(d) = query::distance(&X_OS, c.shape.as_ref(), &Pose::IDENTITY, object.shape())
            {
                best = best.min(d.distance);
            }
        }
    }
    best
}
