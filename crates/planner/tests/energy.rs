//! The contact energy against its analytic value on a sphere.

use graspkit_geometry::{MeshQuery, shapes, validate};
use graspkit_gripper::builtin;
use graspkit_gripper::kinematics::link_poses_in_object;
use graspkit_planner::energy::{contact_energy, contact_energy_unless};
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use proptest::prelude::*;
use std::sync::LazyLock;

/// A 40 mm sphere, built once: 65k triangles.
static SPHERE: LazyLock<MeshQuery> = LazyLock::new(|| {
    let mesh = shapes::sphere(0.04, 256, 128);
    MeshQuery::new(&mesh, &validate(&mesh))
});

proptest! {
    #![proptest_config(ProptestConfig::with_cases(30))]
    #[test]
    fn energy_matches_the_analytic_sphere(
        dir in prop::array::uniform3(-1.0..1.0f64),
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in 0.0..3.1f64,
        distance in 0.12..0.3f64,
        opening in -0.02..0.02f64,
    ) {
        let d = Vec3::from(dir);
        let a = Vec3::from(axis);
        prop_assume!(d.length() > 0.1 && a.length() > 0.1);
        let r = 0.04;
        let object = &*SPHERE;
        let g = builtin::builtin("robotiq-2f85").unwrap();
        let contacts = &g.contact_set("pinch").unwrap().contacts;
        let X_OG = Pose::from_parts(d.normalize() * distance, Rotation::from_axis_angle(a.normalize(), angle));
        let q = g.posture(&[opening]);
        let s = 0.02;
        let got = contact_energy(&g, object, &X_OG, &q, contacts, s);
        let poses = link_poses_in_object(&g, &X_OG, &q);
        let expected: f64 = contacts
            .iter()
            .map(|c| {
                let p = poses[c.link] * c.p_L;
                let n = poses[c.link].rotation * c.n_L;
                let to_centre = -p.normalize();
                1.0 - n.dot(to_centre) + (p.length() - r) / s
            })
            .sum();
        // The 256 × 128 sphere's facets span up to π/128 rad, so the direction to the
        // closest point on the mesh is within half that (0.0123 rad) of the radial one,
        // which moves the cosine term by at most as much; its surface lies within 0.01 mm of
        // the analytic one (5e-4 of distance term).
        let bound = (std::f64::consts::PI / 256.0 + 5e-4) * contacts.len() as f64;
        prop_assert!((got - expected).abs() < bound, "{got} vs {expected}");
    }
}

#[test]
fn a_contact_on_the_surface_facing_it_costs_nothing_and_facing_away_costs_two() {
    let mesh = shapes::cuboid(Vec3::new(0.2, 0.2, 0.2));
    let object = MeshQuery::new(&mesh, &validate(&mesh));
    let g = builtin::builtin("robotiq-2f85").unwrap();
    let q = g.posture(&[0.0]);
    let poses = link_poses_in_object(&g, &Pose::IDENTITY, &q);
    let c = g.contact_set("pinch").unwrap().contacts[0];
    // Put the gripper so that this virtual contact sits on the box's top face (z = 0.1),
    // its normal down into the box: then up, out of it.
    let p = poses[c.link] * c.p_L;
    let n = poses[c.link].rotation * c.n_L;
    for (facing, expected) in [(Vec3::NEG_Z, 0.0), (Vec3::Z, 2.0)] {
        let turn = Rotation::from_rotation_arc(n, facing);
        let p_turned = turn * p;
        let X_OG = Pose::from_parts(Vec3::new(0.0, 0.0, 0.1) - p_turned, turn);
        let e = contact_energy(&g, &object, &X_OG, &q, &[c], 0.02);
        assert!((e - expected).abs() < 1e-9, "{facing}: {e}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]
    /// The early-stopping energy agrees with the full one: None exactly when the full
    /// energy is at or above the bound, else the same bits; and it asks after every
    /// contact but the last, with a bound no higher than the energy.
    #[test]
    fn a_stopped_energy_decides_as_the_full_one(
        dir in prop::array::uniform3(-1.0..1.0f64),
        angle in 0.0..3.1f64,
        distance in 0.05..0.3f64,
        fingers in 0.0..1.0f64,
        bound in 0.0..60.0f64,
    ) {
        let d = Vec3::from(dir);
        prop_assume!(d.length() > 0.1);
        let object = &*SPHERE;
        let g = builtin::builtin("barrett").unwrap();
        let contacts = &g.contact_set("envelope").unwrap().contacts;
        let X_OG = Pose::from_parts(d.normalize() * distance, Rotation::from_axis_angle(Vec3::X, angle));
        let q = g.posture(&[fingers, 0.5]);
        let full = contact_energy(&g, object, &X_OG, &q, contacts, 0.02);
        let asked = std::cell::RefCell::new(Vec::new());
        let rejects = |lower: f64| {
            asked.borrow_mut().push(lower);
            lower >= bound
        };
        let got = contact_energy_unless(&g, object, &X_OG, &q, contacts, 0.02, &rejects);
        match got {
            None => prop_assert!(full >= bound, "stopped below the bound: {full} < {bound}"),
            Some(e) => {
                prop_assert_eq!(e.to_bits(), full.to_bits());
                prop_assert_eq!(asked.borrow().len(), contacts.len() - 1);
            }
        }
        prop_assert!(asked.borrow().iter().all(|&l| l <= full));
        prop_assert!(asked.borrow().windows(2).all(|w| w[0] <= w[1] + 1e-8));
    }
}
