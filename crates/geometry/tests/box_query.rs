//! The oriented-box queries agree with parry3d's general composite-shape queries.

use graspkit_geometry::*;
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use parry3d_f64::query::{self, ShapeCastOptions};
use parry3d_f64::shape::Cuboid;
use proptest::prelude::*;

fn meshes() -> Vec<(Mesh, MeshQuery)> {
    [
        shapes::sphere(0.03, 48, 24),
        shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)),
        shapes::bottle(shapes::BottleSize::default(), 32, 6),
    ]
    .into_iter()
    .map(|m| {
        let q = MeshQuery::new(&m, &validate(&m));
        (m, q)
    })
    .collect()
}

fn pose(p: [f64; 3], axis: [f64; 3], angle: f64) -> Pose {
    let a = Vec3::from_array(axis);
    let rot = if a.length() > 1e-3 {
        Rotation::from_axis_angle(a.normalize(), angle)
    } else {
        Rotation::IDENTITY
    };
    Pose::from_parts(Vec3::from_array(p), rot)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn overlap_matches_parry(
        which in 0usize..3,
        p in prop::array::uniform3(-0.12f64..0.12),
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in 0.0f64..6.3,
        half in prop::array::uniform3(0.002f64..0.03),
    ) {
        let ms = meshes();
        let (_, q) = &ms[which];
        let b = OrientedBox { X_OB: pose(p, axis, angle), half: Vec3::from_array(half) };
        let ours = q.box_touches_surface(&b);
        let parry = query::intersection_test(&b.X_OB, &Cuboid::new(b.half), &Pose::IDENTITY, q.shape()).unwrap().intersecting;
        prop_assert_eq!(ours, parry);
    }

    #[test]
    fn time_of_impact_matches_parry(
        which in 0usize..3,
        p in prop::array::uniform3(-0.15f64..0.15),
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in 0.0f64..6.3,
        half in prop::array::uniform3(0.002f64..0.02),
        v in prop::array::uniform3(-1.0f64..1.0),
    ) {
        let ms = meshes();
        let (_, q) = &ms[which];
        let b = OrientedBox { X_OB: pose(p, axis, angle), half: Vec3::from_array(half) };
        let v = Vec3::from_array(v);
        prop_assume!(v.length() > 0.1);
        let ours = q.cast_box(&b, v, 0.3);
        let options = ShapeCastOptions { max_time_of_impact: 0.3, stop_at_penetration: true, ..ShapeCastOptions::default() };
        let parry = query::cast_shapes(&b.X_OB, v, &Cuboid::new(b.half), &Pose::IDENTITY, Vec3::ZERO, q.shape(), options).unwrap();
        match (ours, parry) {
            (None, None) => {}
            (Some(a), Some(b)) => {
                prop_assert!((a.t - b.time_of_impact).abs() < 1e-9, "ours {} parry {}", a.t, b.time_of_impact);
            }
            (a, b) => prop_assert!(false, "ours {:?} parry {:?}", a, b.map(|h| h.time_of_impact)),
        }
    }
}

#[test]
fn a_box_dropped_on_a_box_lands_on_its_top() {
    let m = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
    let q = MeshQuery::new(&m, &validate(&m));
    let b = OrientedBox {
        X_OB: Pose::from_translation(Vec3::new(0.0, 0.0, 0.2)),
        half: Vec3::splat(0.01),
    };
    let hit = q.cast_box(&b, Vec3::new(0.0, 0.0, -1.0), 1.0).unwrap();
    assert!((hit.t - (0.2 - 0.01 - 0.06)).abs() < 1e-12);
    assert!((hit.point.z - 0.06).abs() < 1e-12);
    assert!((hit.normal - Vec3::Z).length() < 1e-12);
    assert!(q.cast_box(&b, Vec3::new(0.0, 0.0, 1.0), 1.0).is_none());
    assert!(q.cast_box(&b, Vec3::new(0.0, 0.0, -1.0), 0.1).is_none());
}

#[test]
fn a_pad_across_an_edge_reports_the_edge_clipped_to_its_face() {
    // A 20 × 10 × 4 mm pad lying on the top (z = 0.06) of a 60 × 50 × 120 mm box, centred on
    // the top's edge at y = 0.025: that edge runs under the pad from x = -0.01 to 0.01.
    let m = shapes::cuboid(Vec3::new(0.06, 0.05, 0.12));
    let q = MeshQuery::new(&m, &validate(&m));
    let pad = OrientedBox {
        X_OB: Pose::from_translation(Vec3::new(0.0, 0.025, 0.062)),
        half: Vec3::new(0.01, 0.005, 0.002),
    };
    let (points, n) = q.box_face_contacts(&pad, 2, -1.0, 1e-6);
    assert!(!points.is_empty());
    assert_eq!(n, Vec3::NEG_Z);
    for p in &points {
        assert!((p.z - 0.06).abs() < 1e-12, "{p}");
        assert!(
            p.x.abs() <= 0.01 + 1e-12 && (p.y - 0.025).abs() <= 0.005 + 1e-12,
            "{p}"
        );
    }
    // The other faces of the pad hold nothing.
    assert!(q.box_face_contacts(&pad, 2, 1.0, 1e-6).0.is_empty());
    assert!(q.box_face_contacts(&pad, 0, 1.0, 1e-6).0.is_empty());
    for end in [-0.01, 0.01] {
        assert!(
            points
                .iter()
                .any(|p| (*p - Vec3::new(end, 0.025, 0.06)).length() < 1e-9),
            "edge end at x = {end} missing: {points:?}"
        );
    }
    // Lifted 1 mm off the box: nothing.
    let lifted = OrientedBox {
        X_OB: Pose::from_translation(Vec3::new(0.0, 0.025, 0.063)),
        ..pad
    };
    assert!(q.box_face_contacts(&lifted, 2, -1.0, 1e-6).0.is_empty());
}
