//! A posed gripper, the object and contact markers as one OBJ file, so a grasp can be
//! looked at in any 3-D viewer (groups: `object`, one per link, `contacts`).

use crate::contacts::GraspContact;
use crate::kinematics::link_poses_in_object;
use crate::model::Gripper;
use graspkit_geometry::Mesh;
use graspkit_spatial::Vec3;
use parry3d_f64::math::Pose;
use parry3d_f64::shape::{Shape, TypedShape};
use std::fmt::Write as _;

/// Triangles of a collision shape in its own frame (round shapes at 24 segments).
fn shape_triangles(shape: &dyn Shape) -> Option<(Vec<Vec3>, Vec<[u32; 3]>)> {
    Some(match shape.as_typed_shape() {
        TypedShape::Cuboid(s) => s.to_trimesh(),
        TypedShape::Ball(s) => s.to_trimesh(24, 12),
        TypedShape::Cylinder(s) => s.to_trimesh(24),
        TypedShape::Capsule(s) => s.to_trimesh(24, 6),
        TypedShape::ConvexPolyhedron(s) => s.to_trimesh(),
        _ => return None,
    })
}

/// The scene as OBJ text: the object, each link of the gripper at `X_OG` with joints `q`,
/// and a small arrow-like tetrahedron at each contact pointing along its normal (5 mm).
pub fn scene_obj(
    object: &Mesh,
    gripper: &Gripper,
    X_OG: &Pose,
    q: &[f64],
    contacts: &[GraspContact],
) -> String {
    let mut s = String::from("# graspkit grasp scene; units: metres, object frame O\n");
    let mut base = 1u32;
    let mut group = |s: &mut String, name: &str, vertices: &[Vec3], triangles: &[[u32; 3]]| {
        let _ = writeln!(s, "g {name}");
        for v in vertices {
            let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
        }
        for [a, b, c] in triangles {
            let _ = writeln!(s, "f {} {} {}", a + base, b + base, c + base);
        }
        base += vertices.len() as u32;
    };
    group(&mut s, "object", object.vertices(), object.triangles());
    let poses = link_poses_in_object(gripper, X_OG, q);
    for (l, link) in gripper.links.iter().enumerate() {
        let mut vertices = Vec::new();
        let mut triangles = Vec::new();
        for c in &link.collision {
            let Some((v, t)) = shape_triangles(c.shape.as_ref()) else {
                continue;
            };
            let X_OS = poses[l] * c.X_LS;
            let offset = vertices.len() as u32;
            vertices.extend(v.into_iter().map(|p| X_OS * p));
            triangles.extend(
                t.into_iter()
                    .map(|[a, b, c]| [a + offset, b + offset, c + offset]),
            );
        }
        if !triangles.is_empty() {
            group(&mut s, &link.name, &vertices, &triangles);
        }
    }
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for c in contacts {
        // A thin tetrahedron from 5 mm outside the surface to the contact point.
        let (t1, t2) = graspkit_quality::tangent_basis(c.normal);
        let tail = c.point - 0.005 * c.normal;
        let o = vertices.len() as u32;
        vertices.extend([
            c.point,
            tail + 0.001 * t1,
            tail - 0.0005 * t1 + 0.00087 * t2,
            tail - 0.0005 * t1 - 0.00087 * t2,
        ]);
        triangles.extend([
            [o, o + 1, o + 2],
            [o, o + 2, o + 3],
            [o, o + 3, o + 1],
            [o + 1, o + 3, o + 2],
        ]);
    }
    if !triangles.is_empty() {
        group(&mut s, "contacts", &vertices, &triangles);
    }
    s
}
