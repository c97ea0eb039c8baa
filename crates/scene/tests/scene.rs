//! The grasp scene read back from its GLB and OBJ forms.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_scene::GraspScene;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

fn jaw_on_box() -> (GraspScene, GraspEvaluation) {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let mesh = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
    let object = MeshQuery::new(&mesh, &validate(&mesh));
    let X_OG = Pose::from_parts(
        Vec3::new(0.0, 0.0, 0.03),
        Rotation::from_axis_angle(Vec3::X, PI),
    );
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.0781,
            mu: 0.5,
            edges: 8,
        },
    };
    let r = evaluate_grasp(
        &g,
        &object,
        &frame,
        &X_OG,
        &g.posture(&[f64::INFINITY]),
        true,
    );
    (GraspScene::new(&mesh, &g, &X_OG, &r.q, &r.contacts), r)
}

#[test]
fn glb_holds_every_part_with_flat_triangles_and_true_bounds() {
    let (scene, r) = jaw_on_box();
    assert!(!r.contacts.is_empty());
    let bytes = scene.to_glb();
    let gltf = gltf::Gltf::from_slice(&bytes).expect("valid GLB");
    let blob = gltf.blob.as_deref().expect("binary chunk");
    let names: Vec<&str> = gltf.nodes().filter_map(|n| n.name()).collect();
    let expected: Vec<&str> = scene.parts.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, expected);
    assert_eq!(names.first(), Some(&"object"));
    assert_eq!(names.last(), Some(&"contacts"));
    for (node, part) in gltf.nodes().zip(&scene.parts) {
        let prim = node.mesh().unwrap().primitives().next().unwrap();
        let reader = prim.reader(|_| Some(blob));
        let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
        let normals: Vec<[f32; 3]> = reader.read_normals().unwrap().collect();
        assert_eq!(positions.len(), 3 * part.triangles.len(), "{}", part.name);
        assert_eq!(normals.len(), positions.len());
        // Every stored vertex is one of the part's vertices (to f32 precision).
        for (k, p) in positions.iter().enumerate() {
            let v = part.vertices[part.triangles[k / 3][k % 3] as usize];
            let d = Vec3::new(p[0] as f64, p[1] as f64, p[2] as f64) - v;
            assert!(d.length() < 1e-6, "{} vertex {k} off by {d}", part.name);
        }
        for n in &normals {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-5);
        }
        let b = prim.bounding_box();
        let lo = part.vertices.iter().fold(Vec3::INFINITY, |a, v| a.min(*v));
        let hi = part
            .vertices
            .iter()
            .fold(Vec3::NEG_INFINITY, |a, v| a.max(*v));
        for k in 0..3 {
            assert!((b.min[k] as f64 - lo[k]).abs() < 1e-6);
            assert!((b.max[k] as f64 - hi[k]).abs() < 1e-6);
        }
    }
    // The object is the 60 × 50 × 120 mm box.
    let b = gltf
        .nodes()
        .next()
        .unwrap()
        .mesh()
        .unwrap()
        .primitives()
        .next()
        .unwrap()
        .bounding_box();
    assert!((b.max[1] - b.min[1] - 0.05).abs() < 1e-6);
}

#[test]
fn obj_groups_match_the_parts() {
    let (scene, _) = jaw_on_box();
    let text = scene.to_obj();
    let groups: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("g ")).collect();
    let expected: Vec<&str> = scene.parts.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(groups, expected);
    let faces = text.lines().filter(|l| l.starts_with("f ")).count();
    assert_eq!(
        faces,
        scene.parts.iter().map(|p| p.triangles.len()).sum::<usize>()
    );
}
