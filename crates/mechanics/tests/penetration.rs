//! Cross-check: the box path of `penetrating_links` against parry's penetration depth.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::*;
use graspkit_mechanics::evaluate::{PENETRATION_TOLERANCE, penetrating_links};
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use parry3d_f64::query;
use proptest::prelude::*;

fn one_box(half: Vec3) -> Gripper {
    Gripper::new(
        "test",
        "box",
        vec![Link {
            name: "pad".into(),
            collision: vec![Collision::cuboid(Pose::IDENTITY, half)],
        }],
        vec![],
        Pose::IDENTITY,
        Eigengrasps {
            mean: vec![],
            basis: vec![],
            bounds: vec![],
        },
        vec![],
    )
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn box_penetration_agrees_with_parry_outside_a_thin_band(
        hx in 0.002..0.02f64, hy in 0.002..0.02f64, hz in 0.002..0.02f64,
        dir in prop::array::uniform3(-1.0..1.0f64),
        gap in -0.004..0.004f64,
        axis in prop::array::uniform3(-1.0..1.0f64), angle in 0.0..3.2f64,
    ) {
        let mesh = shapes::sphere(0.03, 48, 24);
        let object = MeshQuery::new(&mesh, &validate(&mesh));
        let half = Vec3::new(hx, hy, hz);
        let g = one_box(half);
        let d = Vec3::from(dir);
        prop_assume!(d.length() > 0.1);
        let a = Vec3::from(axis);
        prop_assume!(a.length() > 0.1);
        let rotation = Rotation::from_axis_angle(a.normalize(), angle);
        // Place the box so its lowest point along -d sits `gap` outside the sphere.
        let n = d.normalize();
        let extent = (rotation.inverse() * n).abs().dot(half);
        let X_OG = Pose::from_parts(n * (0.03 + extent + gap), rotation);
        let depth = query::contact(&X_OG, &parry3d_f64::shape::Cuboid::new(half), &Pose::IDENTITY, object.shape(), 0.0)
            .unwrap()
            .map_or(f64::INFINITY, |c| c.dist);
        let hit = !penetrating_links(&g, &X_OG, &[], &object).is_empty();
        let tol = PENETRATION_TOLERANCE;
        // The tessellated sphere lies up to ~0.1 mm inside the analytic one: judge by
        // parry's depth on the same mesh, leaving a band of one tolerance either side.
        if depth < -2.0 * tol {
            prop_assert!(hit, "depth {depth} not reported");
        }
        if depth > 0.0 {
            prop_assert!(!hit, "reported with a gap of {depth}");
        }
    }
}
