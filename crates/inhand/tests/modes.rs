//! Grasp modes (thesis §3.2.3): a finger never leaves its smooth surface, so an object's
//! grasps split into modes at sharp edges, and plans between modes are refused at once.

use graspkit_geometry::{Mesh, shapes};
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::Primitive;
use graspkit_inhand::modes::{ModeOptions, grasp_modes};
use graspkit_inhand::plan::{InHandSpace, PlanSettings, plan};
use graspkit_spatial::{Pose, Rotation, Vec3};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::FRAC_PI_2;

fn space(mesh: &Mesh) -> InHandSpace {
    InHandSpace::new(mesh, &builtin("bop").unwrap(), PlanSettings::default()).unwrap()
}

fn modes_only(grasps: usize) -> ModeOptions {
    ModeOptions {
        grasps,
        connect: 0,
        ..Default::default()
    }
}

/// A cylinder of radius 25 mm, 50 mm long, its rims rounded by quarter circles of `f` in
/// four steps (22.5° each, below the 40° crease).
fn rounded_cylinder(f: f64) -> Mesh {
    shapes::rounded_cylinder(0.025, 0.05, f, 4, 48)
}

#[test]
fn a_cube_has_a_mode_per_ordered_face_pair_a_sphere_one_a_cylinder_three() {
    let cube = grasp_modes(
        &mut space(&shapes::cuboid(Vec3::splat(0.05))),
        &modes_only(120),
    );
    assert_eq!(cube.patches, 6);
    assert_eq!(cube.modes.len(), 6, "{:?}", cube.modes);
    // Opposite faces, each way round: the labels pair up as a|b and b|a.
    for m in &cube.modes {
        let swapped = (m.label.high, m.label.low);
        assert!(
            cube.modes
                .iter()
                .any(|n| (n.label.low, n.label.high) == swapped)
        );
    }
    let sphere = grasp_modes(&mut space(&shapes::sphere(0.025, 48, 24)), &modes_only(60));
    assert_eq!(sphere.modes.len(), 1);
    assert!(sphere.cross_mode.is_none());
    let cylinder = grasp_modes(
        &mut space(&shapes::cylinder(0.025, 0.05, 48)),
        &modes_only(120),
    );
    assert_eq!(cylinder.patches, 3);
    // The side (both fingers on it) and the two caps each way round.
    assert_eq!(cylinder.modes.len(), 3, "{:?}", cylinder.modes);
    let side = &cylinder.modes[0];
    assert_eq!(side.label.low, side.label.high);
    assert!(cylinder.cross_mode.is_some_and(|c| c.refused));
}

#[test]
fn rounding_the_rims_joins_the_cylinders_modes_as_lower_curvature_does_in_fig_3_6() {
    let r = grasp_modes(&mut space(&rounded_cylinder(0.008)), &modes_only(80));
    assert_eq!(r.patches, 1);
    assert_eq!(r.modes.len(), 1, "{:?}", r.modes);
}

#[test]
fn a_square_pyramid_has_no_valid_grasp_as_the_thesis_found() {
    let pyramid = shapes::revolve(
        "pyramid",
        &[(0.0, 0.0), (0.05 / 2f64.sqrt(), 0.0), (0.0, 0.05)],
        4,
    );
    let r = grasp_modes(
        &mut space(&pyramid),
        &ModeOptions {
            max_draws: 3000,
            ..modes_only(10)
        },
    );
    assert_eq!(r.draws, 3000);
    assert_eq!(r.grasps, 0);
    assert!(r.modes.is_empty());
}

#[test]
fn the_hull_bridges_an_indentation_that_splits_the_meshs_side_as_in_fig_3_7() {
    let indented = shapes::grooved_cylinder(0.025, 0.08, 0.035, 0.045, 0.004, 48);
    let mut s = space(&indented);
    let report = grasp_modes(&mut s, &modes_only(120));
    assert_eq!(report.patches, 3);
    assert_eq!(report.surfaces, 7);
    let side = &report.modes[0];
    assert_eq!(side.label.low, side.label.high);
    assert!(side.surfaces >= 3, "{side:?}");
    // A Z-translation along the axis (the cylinder upright in G, fingers on its side),
    // 40 mm toward the palm: the contact's centre passes from the lower side onto the
    // indentation. The model (the hull) keeps the mode; the mesh's surface under the
    // fingers changes.
    let start = s.object.settle(&Pose::IDENTITY).unwrap();
    let mode = s.mode_of(&start).unwrap();
    let mut at = start;
    let mut surfaces = std::collections::BTreeSet::new();
    for _ in 0..20 {
        at = s
            .object
            .apply(&at, Primitive::Translate, -0.002, 0.002)
            .unwrap();
        assert_eq!(s.mode_of(&at), Some(mode));
        surfaces.insert(s.surfaces_of(&at).unwrap());
    }
    assert!(surfaces.len() >= 2, "{surfaces:?}");
}

#[test]
fn a_cube_turns_within_the_alignment_angle_but_not_over_its_edge() {
    let s = space(&shapes::cuboid(Vec3::splat(0.05)));
    let start = s.object.settle(&Pose::IDENTITY).unwrap();
    let o = &s.object;
    assert!(o.apply(&start, Primitive::Pitch, 0.3, 0.002).is_some());
    assert!(o.apply(&start, Primitive::Pitch, -0.3, 0.002).is_some());
    assert!(o.apply(&start, Primitive::Pitch, 0.4, 0.002).is_none());
    assert!(
        o.apply(&start, Primitive::Pitch, FRAC_PI_2, 0.002)
            .is_none()
    );
    // Spinning on its faces is free.
    assert!(o.apply(&start, Primitive::Roll, 3.0, 0.002).is_some());
}

#[test]
fn a_plan_between_modes_is_refused_without_search() {
    let mut s = space(&shapes::cuboid(Vec3::splat(0.05)));
    let a = s.object.settle(&Pose::IDENTITY).unwrap();
    // The same cube gripped on its x faces instead of its y faces.
    let b = s
        .object
        .settle(&Pose::from_rotation(Rotation::from_axis_angle(
            Vec3::Z,
            FRAC_PI_2,
        )))
        .unwrap();
    assert_ne!(s.mode_of(&a), s.mode_of(&b));
    let p = plan(&mut s, &a, &b, 0).unwrap();
    assert!(p.unreachable && !p.solved);
    assert_eq!((p.iterations, p.nodes), (0, 0));
    assert!(p.steps.is_empty());
    // Within one mode the planner searches.
    let c = s
        .object
        .apply(&a, Primitive::Translate, 0.01, 0.002)
        .unwrap();
    let q = plan(&mut s, &a, &c, 0).unwrap();
    assert!(!q.unreachable && q.solved, "{q:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// No primitive step changes the mode: the model never carries a finger over an edge
    /// sharper than the crease.
    #[test]
    fn primitive_steps_never_change_the_mode(seed in 0u64..10_000, kind in 0usize..3, object in 0usize..3) {
        let mesh = match object {
            0 => shapes::cuboid(Vec3::new(0.05, 0.04, 0.03)),
            1 => shapes::cylinder(0.025, 0.05, 48),
            _ => rounded_cylinder(0.004),
        };
        let s = space(&mesh);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let Some(start) = (0..1000).find_map(|_| s.sample_grasp(&mut rng)) else {
            return Err(TestCaseError::fail("no grasp sampled"));
        };
        let mode = s.mode_of(&start);
        prop_assert!(mode.is_some());
        let primitive = Primitive::ALL[kind];
        let amount = if primitive == Primitive::Translate { 0.03 } else { 3.0 };
        for sign in [1.0, -1.0] {
            for k in 1..=30 {
                match s.object.apply(&start, primitive, sign * amount * k as f64 / 30.0, 0.002) {
                    Some(X) => prop_assert_eq!(s.mode_of(&X), mode),
                    None => break,
                }
            }
        }
    }
}
