//! Grasp-to-grasp planning with the quasi-static primitive model.

use graspkit_geometry::shapes;
use graspkit_gripper::builtin::builtin;
use graspkit_inhand::Primitive;
use graspkit_inhand::metric::grasp_distance;
use graspkit_inhand::plan::{InHandSpace, PlanSettings, plan};
use graspkit_spatial::{Pose, Vec3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn sphere_space() -> InHandSpace {
    let g = builtin("bop").unwrap();
    InHandSpace::new(&shapes::sphere(0.025, 48, 24), &g, PlanSettings::default()).unwrap()
}

#[test]
fn the_model_turns_and_moves_a_held_sphere_about_its_contacts() {
    let space = sphere_space();
    let o = &space.object;
    let start = o.settle(&Pose::IDENTITY).unwrap();
    // Pitch by 0.5 rad: the sphere turns about x through its centre, which stays put.
    let p = o.apply(&start, Primitive::Pitch, 0.5, 0.002).unwrap();
    let (axis, angle) = p.rotation.to_axis_angle();
    assert!((angle - 0.5).abs() < 1e-9 && (axis - Vec3::X).length() < 1e-9);
    assert!(p.translation.length() < 1e-3, "{:?}", p.translation);
    // Translation moves it along z; past the belts' end it is no longer a grasp.
    let t = o.apply(&start, Primitive::Translate, 0.02, 0.002).unwrap();
    assert!((t.translation.z - 0.02).abs() < 1e-12);
    assert!(o.apply(&start, Primitive::Translate, 0.06, 0.002).is_none());
    // Toward the palm it stops where the sphere would hit it (25 mm radius, palm 43 mm down).
    assert!(
        o.apply(&start, Primitive::Translate, -0.015, 0.002)
            .is_some()
    );
    assert!(
        o.apply(&start, Primitive::Translate, -0.02, 0.002)
            .is_none()
    );
}

#[test]
fn most_sphere_grasp_pairs_are_planned_and_the_steps_replay_to_the_goal() {
    // Measured on 20 pairs: 18 to 20 solved (docs/inhand.md); 10 pairs here, 8 must be.
    let mut space = sphere_space();
    let tol = PlanSettings::default().tolerance;
    let mut solved = 0;
    for k in 0..10u64 {
        let mut rng = ChaCha8Rng::seed_from_u64(1000 + k);
        let mut draw = || {
            (0..1000)
                .find_map(|_| space.sample_grasp(&mut rng))
                .unwrap()
        };
        let (a, b) = (draw(), draw());
        let p = plan(&mut space, &a, &b, k).unwrap();
        if !p.solved {
            continue;
        }
        solved += 1;
        assert!(p.error < tol);
        // Replaying the steps in the model lands where the plan says, and at the goal.
        let mut at = p.start;
        for s in &p.steps {
            at = space
                .object
                .apply(&at, s.primitive, s.amount, 0.002)
                .unwrap();
            // Bit for bit (a distance would add acos's rounding, ~1e-9 m).
            assert_eq!(
                (at.translation, at.rotation),
                (s.X_GO.translation, s.X_GO.rotation)
            );
        }
        assert!(grasp_distance(&at, &p.goal) < tol);
        if k == 0 {
            let again = plan(&mut sphere_space(), &a, &b, k).unwrap();
            assert_eq!(again.steps, p.steps, "the same seed gives the same plan");
        }
    }
    assert!(solved >= 8, "{solved} of 10 solved");
}

#[test]
fn an_invalid_grasp_is_named() {
    let mut space = sphere_space();
    // 10 cm off along z: off the belts.
    let off = Pose::from_translation(Vec3::new(0.0, 0.0, 0.1));
    assert_eq!(
        plan(&mut space, &off, &Pose::IDENTITY, 0).unwrap_err(),
        "start"
    );
    assert_eq!(
        plan(&mut space, &Pose::IDENTITY, &off, 0).unwrap_err(),
        "goal"
    );
}

#[test]
fn sampled_grasps_are_valid_antipodal_grasps() {
    let space = sphere_space();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut n = 0;
    for _ in 0..200 {
        if let Some(X) = space.sample_grasp(&mut rng) {
            n += 1;
            let c = space.object.contacts(&X).unwrap();
            assert!((c.width() - 0.05).abs() < 1e-3, "{c:?}");
            assert!(c.midpoint().y.abs() < 1e-12);
            // Sampled grasps are already centred: settling moves them by rounding only.
            let again = space.object.settle(&X).unwrap();
            assert!((again.translation - X.translation).length() < 1e-12);
            assert_eq!(again.rotation, X.rotation);
        }
    }
    assert!(n > 100, "{n} of 200 accepted");
}
