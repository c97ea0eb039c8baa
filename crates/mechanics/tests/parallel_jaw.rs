//! The parallel jaw closing on analytic objects, collision, and description validation.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use std::f64::consts::PI;

fn query(mesh: &graspkit_geometry::Mesh) -> MeshQuery {
    MeshQuery::new(mesh, &validate(mesh))
}

/// Grasp from above: G's +z points down (-z of O), its closing axis y is -y of O.
fn from_above(z: f64) -> Pose {
    Pose::from_parts(
        Vec3::new(0.0, 0.0, z),
        Rotation::from_axis_angle(Vec3::X, PI),
    )
}

fn open(g: &Gripper) -> Vec<f64> {
    g.posture(&[f64::INFINITY])
}

#[test]
fn closing_across_a_box_stops_at_its_width_with_face_contacts() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let box_mesh = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
    let object = query(&box_mesh);
    // Box top at z = 0.06; G 30 mm below it, palm 20 mm above it.
    let X_OG = from_above(0.03);
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / 0.0781,
            mu: 0.5,
            edges: 8,
        },
    };
    let result = evaluate_grasp(&g, &object, &frame, &X_OG, &open(&g), true);
    let opening = result.q[0] + result.q[1];
    assert!((opening - 0.05).abs() < 5e-4, "opening {opening}");
    assert!(result.collision.is_empty(), "{:?}", result.collision);
    let y_G = X_OG.rotation * Vec3::Y;
    assert!(result.contacts.len() >= 4, "{:?}", result.contacts);
    let mut sides = [0, 0];
    for c in &result.contacts {
        assert!(
            (c.point.y.abs() - 0.025).abs() < 1e-6,
            "contact off the faces: {c:?}"
        );
        assert!(
            c.normal.dot(y_G).abs() > 1.0 - 1e-9,
            "normal not along ±y of G: {c:?}"
        );
        assert!(
            c.normal.dot(-c.point) > 0.0,
            "normal must point into the object: {c:?}"
        );
        sides[(c.point.y > 0.0) as usize] += 1;
    }
    assert!(sides[0] > 0 && sides[1] > 0);
    // Pads flat on both faces resist every wrench.
    assert!(result.quality.force_closure, "{:?}", result.quality);
}

#[test]
fn closing_on_a_sphere_touches_at_the_predicted_points() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let r = 0.03;
    let sphere = shapes::sphere(r, 64, 32);
    let object = query(&sphere);
    let X_OG = from_above(0.0);
    let frame = ObjectFrame {
        center: Vec3::ZERO,
        model: QualityModel {
            torque_scale: 1.0 / r,
            mu: 0.5,
            edges: 8,
        },
    };
    let result = evaluate_grasp(&g, &object, &frame, &X_OG, &open(&g), true);
    assert_eq!(result.contacts.len(), 2, "{:?}", result.contacts);
    for c in &result.contacts {
        let predicted = Vec3::new(0.0, r * c.point.y.signum(), 0.0);
        assert!(c.point.distance(predicted) < 5e-4, "{c:?} vs {predicted:?}");
        assert!(c.normal.dot(-predicted.normalize()) > 0.99, "{c:?}");
    }
    assert!((result.q[0] + result.q[1] - 2.0 * r).abs() < 5e-4);
    // Two point contacts cannot resist torque about the line joining them.
    assert!(!result.quality.force_closure);
}

#[test]
fn off_centre_box_stops_at_the_first_touch() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let object = query(&shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)));
    // Shift G by 10 mm along O's y. The left finger (G's +y, O's -y) sits 35 mm from its
    // face, the right one 15 mm: both travel together, so the left touches after 7.5 mm.
    let mut X_OG = from_above(0.03);
    X_OG.translation.y = 0.01;
    let closing = close::close(&g, &X_OG, &open(&g), &object);
    assert_eq!(
        closing.touching,
        vec![g.link_index("left_finger").unwrap()],
        "{closing:?}"
    );
    assert!((closing.q[0] - 0.035).abs() < 1e-6, "{closing:?}");
    assert_eq!(closing.q[0], closing.q[1]);
}

#[test]
fn a_pre_shape_inside_the_object_is_reported_not_closed() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let object = query(&shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)));
    let X_OG = from_above(-0.1); // palm buried in the box
    let closing = close::close(&g, &X_OG, &open(&g), &object);
    assert!(!closing.blocked_at_start.is_empty());
    assert!(closing.touching.is_empty());
    let far = from_above(1.0);
    assert!(collision::colliding_links(&g, &far, &open(&g), &object).is_empty());
    let d = collision::min_distance(&g, &far, &open(&g), &object);
    // Nearest: a pad tip edge (19 mm past G, inner face 42.5 mm out along y) and the box's
    // top edge (z = 0.06, y = 0.025).
    let expected = ((1.0f64 - 0.019 - 0.06).powi(2) + (0.0425f64 - 0.025).powi(2)).sqrt();
    assert!((d - expected).abs() < 1e-9, "{d} vs {expected}");
}

#[test]
fn kinematics_moves_each_pad_by_its_joint_value() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    for q in [0.0, 0.01, 0.0425] {
        let mut v = vec![q, 0.0];
        g.apply_mimic(&mut v);
        let X_EL = kinematics::link_poses(&g, &v);
        assert!((X_EL[1].translation.y - q).abs() < 1e-15);
        assert!((X_EL[2].translation.y + q).abs() < 1e-15);
    }
    // Eigengrasp amplitude maps to the opening and is clamped to the limits.
    assert_eq!(g.posture(&[-1.0]), vec![0.0, 0.0]);
    assert_eq!(g.posture(&[0.0]), vec![0.02125, 0.02125]);
}

fn simple(joints: Vec<Joint>) -> Result<Gripper, GripperError> {
    let link = |n: &str| Link {
        name: n.into(),
        collision: vec![],
    };
    let n = joints.len();
    Gripper::new(
        "test.yaml",
        "test",
        vec![link("base"), link("a"), link("b")],
        joints,
        Pose::IDENTITY,
        Eigengrasps {
            mean: vec![0.0; n],
            basis: vec![],
            bounds: vec![],
        },
        vec![],
    )
}

fn joint(name: &str, parent: usize, child: usize) -> Joint {
    Joint {
        name: name.into(),
        kind: JointKind::Revolute,
        parent,
        child,
        X_PJ: Pose::IDENTITY,
        axis: Vec3::Z,
        lower: -1.0,
        upper: 1.0,
        mimic: None,
        closing_velocity: 1.0,
        keeps_closing: false,
        effort: None,
        spring: None,
    }
}

#[test]
fn inconsistent_descriptions_are_rejected_with_the_element() {
    let ok = simple(vec![joint("j1", 0, 1), joint("j2", 1, 2)]);
    assert!(ok.is_ok());
    let err = |js: Vec<Joint>| simple(js).err().expect("an error").to_string();
    let e = err(vec![joint("j1", 0, 1), joint("j2", 2, 1)]);
    assert!(
        e.contains("test.yaml") && e.contains("two parent joints"),
        "{e}"
    );
    let e = err(vec![joint("j1", 2, 1), joint("j2", 1, 2)]);
    assert!(e.contains("cycle"), "{e}");
    let mut inverted = joint("j1", 0, 1);
    inverted.lower = 2.0;
    let e = err(vec![inverted, joint("j2", 1, 2)]);
    assert!(e.contains("joint 'j1'") && e.contains("inverted"), "{e}");
    let mut nan = joint("j1", 0, 1);
    nan.upper = f64::NAN;
    assert!(err(vec![nan, joint("j2", 1, 2)]).contains("finite"));
    let mut dangling = joint("j2", 1, 2);
    dangling.mimic = Some(Mimic {
        joint: 7,
        multiplier: 1.0,
        offset: 0.0,
    });
    assert!(err(vec![joint("j1", 0, 1), dangling]).contains("mimic"));
    assert!(err(vec![joint("j1", 0, 1), joint("j1", 1, 2)]).contains("duplicate"));
    assert!(err(vec![joint("j1", 0, 1)]).contains("not connected"));
}

#[test]
fn joints_given_child_first_are_sorted_parent_first() {
    let mut second = joint("j2", 1, 2);
    second.mimic = Some(Mimic {
        joint: 1,
        multiplier: 2.0,
        offset: 0.0,
    });
    let link = |n: &str| Link {
        name: n.into(),
        collision: vec![],
    };
    // Regression: eigengrasp vectors were left in the caller's order after the sort.
    let g = Gripper::new(
        "test.yaml",
        "test",
        vec![link("base"), link("a"), link("b")],
        vec![second, joint("j1", 0, 1)],
        Pose::IDENTITY,
        Eigengrasps {
            mean: vec![0.0, 0.25],
            basis: vec![vec![0.0, 1.0]],
            bounds: vec![(-1.0, 1.0)],
        },
        vec![],
    )
    .unwrap();
    assert_eq!(g.joints()[0].name, "j1");
    assert_eq!(g.eigengrasps().mean, vec![0.25, 0.0]);
    assert_eq!(g.eigengrasps().basis, vec![vec![1.0, 0.0]]);
    assert_eq!(g.posture(&[0.5])[0], 0.75);
    assert_eq!(g.joints()[1].mimic.unwrap().joint, 0);
    let mut q = vec![0.3, 0.0];
    g.apply_mimic(&mut q);
    assert_eq!(q[1], 0.6);
}

#[test]
fn a_table_under_the_object_is_an_obstacle_for_low_grasps() {
    let g = builtin::builtin("robotiq-2f85").unwrap();
    // A 1 m × 1 m × 2 cm table whose top is 5 mm below the box bottom (z = -0.06).
    let table_mesh = shapes::cuboid(Vec3::new(1.0, 1.0, 0.02));
    let table_mesh = graspkit_geometry::Mesh::new(
        "table",
        table_mesh
            .vertices()
            .iter()
            .map(|v| *v + Vec3::new(0.0, 0.0, -0.075))
            .collect(),
        table_mesh.triangles().to_vec(),
    )
    .unwrap();
    let table = query(&table_mesh);
    let q = open(&g);
    assert!(
        collision::links_hitting_obstacles(&g, &from_above(0.03), &q, std::slice::from_ref(&table))
            .is_empty()
    );
    // Reaching 80 mm lower puts the pad tips into the table.
    let low = collision::links_hitting_obstacles(&g, &from_above(-0.05), &q, &[table]);
    assert!(
        low.contains(&g.link_index("left_finger").unwrap()),
        "{low:?}"
    );
}
