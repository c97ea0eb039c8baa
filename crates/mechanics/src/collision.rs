//! Gripper-vs-object collision (parry3d-f64).

use graspkit_geometry::{MeshQuery, OrientedBox};
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_gripper::model::Gripper;
use graspkit_spatial::Pose;
use parry3d_f64::bounding_volume::BoundingVolume;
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
    (0..gripper.links().len())
        .filter(|&l| link_collides(gripper, l, &poses[l], object))
        .collect()
}

/// Whether any link of the gripper at `X_OG` with joints `q` overlaps the object (stops at
/// the first one: the planners' inner-loop test).
pub fn in_collision(gripper: &Gripper, X_OG: &Pose, q: &[f64], object: &MeshQuery) -> bool {
    let poses = link_poses_in_object(gripper, X_OG, q);
    (0..gripper.links().len()).any(|l| link_collides(gripper, l, &poses[l], object))
}

/// Whether link `l` at `X_OL` overlaps the object.
pub fn link_collides(gripper: &Gripper, l: usize, X_OL: &Pose, object: &MeshQuery) -> bool {
    let object_aabb = object.shape().local_aabb();
    gripper.links()[l].collision.iter().any(|c| {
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
    for (l, link) in gripper.links().iter().enumerate() {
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

/// Whether collision shape `c` at `X_OS` is within `tolerance` (metres) of the object's
/// surface or overlaps it (for a box, within the tolerance along each of its axes, so up
/// to √3 times it off a corner). A box is grown by the tolerance and tested against the surface
/// triangles the BVH leaves it (the fast path every cuboid link takes); other shapes use
/// parry's contact query with the tolerance as its prediction distance, which prunes the
/// BVH by it, where an exact distance would visit every nearby triangle.
pub fn shape_touches(
    c: &graspkit_gripper::model::Collision,
    X_OS: &Pose,
    object: &MeshQuery,
    tolerance: f64,
) -> bool {
    match c.shape.as_cuboid() {
        Some(b) => object.box_touches_surface(&OrientedBox {
            X_OB: *X_OS,
            half: b.half_extents + graspkit_spatial::Vec3::splat(tolerance),
        }),
        None => query::contact(
            X_OS,
            c.shape.as_ref(),
            &Pose::IDENTITY,
            object.shape(),
            tolerance,
        )
        .ok()
        .flatten()
        .is_some(),
    }
}

/// Whether two links are joined by a joint, directly or through links without collision
/// geometry (a spread knuckle between palm and finger): such pairs touch by design and are
/// not checked against each other.
pub fn adjacent(gripper: &Gripper, a: usize, b: usize) -> bool {
    // The nearest ancestor that has collision geometry.
    let solid_parent = |l: usize| {
        let mut cur = l;
        while let Some(j) = gripper.parent_joint(cur) {
            cur = gripper.joints()[j].parent;
            if !gripper.links()[cur].collision.is_empty() {
                return Some(cur);
            }
        }
        None
    };
    solid_parent(a) == Some(b) || solid_parent(b) == Some(a)
}

/// Whether links `a` at `X_Oa` and `b` at `X_Ob` overlap (convex shape pairs, parry).
pub fn links_overlap(gripper: &Gripper, a: usize, X_Oa: &Pose, b: usize, X_Ob: &Pose) -> bool {
    gripper.links()[a].collision.iter().any(|ca| {
        let X_OA = *X_Oa * ca.X_LS;
        let aabb_a = ca.shape.compute_aabb(&X_OA);
        gripper.links()[b].collision.iter().any(|cb| {
            let X_OB = *X_Ob * cb.X_LS;
            aabb_a.intersects(&cb.shape.compute_aabb(&X_OB))
                && query::intersection_test(&X_OA, ca.shape.as_ref(), &X_OB, cb.shape.as_ref())
                    .is_ok_and(|i| i.intersecting)
        })
    })
}

/// Pairs of non-adjacent links of the gripper that overlap each other at joint values `q`.
pub fn self_collisions(gripper: &Gripper, q: &[f64]) -> Vec<(usize, usize)> {
    let poses = graspkit_gripper::kinematics::link_poses(gripper, q);
    let n = gripper.links().len();
    let mut pairs = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            if !adjacent(gripper, a, b) && links_overlap(gripper, a, &poses[a], b, &poses[b]) {
                pairs.push((a, b));
            }
        }
    }
    pairs
}

/// Links of the gripper at `X_OG` with joints `q` overlapping any of the scene `obstacles`
/// (meshes in the object frame O: a table, a bin wall, a neighbouring object).
pub fn links_hitting_obstacles(
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    obstacles: &[MeshQuery],
) -> Vec<usize> {
    let poses = link_poses_in_object(gripper, X_OG, q);
    (0..gripper.links().len())
        .filter(|&l| {
            obstacles
                .iter()
                .any(|o| link_collides(gripper, l, &poses[l], o))
        })
        .collect()
}

/// First contact of one collision shape, at `X_OS` in O, moving by `t * v` for
/// `0 <= t <= max_t`, with the object: the travel and the contact point on the object (O).
/// Boxes take the oriented-box cast; other shapes parry's general shape cast.
pub fn cast_shape(
    col: &graspkit_gripper::model::Collision,
    X_OS: &Pose,
    v: graspkit_spatial::Vec3,
    max_t: f64,
    object: &MeshQuery,
) -> Option<(f64, graspkit_spatial::Vec3)> {
    match col.shape.as_cuboid() {
        Some(cuboid) => object
            .cast_box(
                &OrientedBox {
                    X_OB: *X_OS,
                    half: cuboid.half_extents,
                },
                v,
                max_t,
            )
            .map(|h| (h.t, h.point)),
        None => {
            let options = query::ShapeCastOptions {
                max_time_of_impact: max_t,
                stop_at_penetration: true,
                ..query::ShapeCastOptions::default()
            };
            query::cast_shapes(
                X_OS,
                v,
                col.shape.as_ref(),
                &Pose::IDENTITY,
                graspkit_spatial::Vec3::ZERO,
                object.shape(),
                options,
            )
            .ok()
            .flatten()
            .map(|h| (h.time_of_impact, h.witness2))
        }
    }
}
