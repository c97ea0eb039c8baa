//! The arm's collision model: analytic placements, the pair rules, the swept-motion bound.

use graspkit_motion::edge::segment_hit;
use graspkit_motion::{ArmModel, Resolution, Scratch, SweepBound, World, box_obstacle};
use graspkit_spatial::{Pose, Vec3};
use proptest::prelude::*;

const HOME: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

fn panda_with_hand() -> ArmModel {
    let g = graspkit_gripper::builtin::builtin("panda-hand").expect("built in");
    ArmModel::panda()
        .with_gripper(&g, &Pose::IDENTITY, &g.open_posture())
        .expect("the open posture")
}

#[test]
fn the_panda_has_a_body_per_link_and_is_free_at_home() {
    let m = panda_with_hand();
    let arm: Vec<&str> = m
        .bodies
        .iter()
        .filter(|b| b.group == graspkit_motion::BodyGroup::Arm)
        .map(|b| b.name.as_str())
        .collect();
    assert_eq!(
        arm,
        (0..8).map(|i| format!("panda_link{i}")).collect::<Vec<_>>()
    );
    assert!(
        m.bodies
            .iter()
            .any(|b| b.group == graspkit_motion::BodyGroup::Gripper)
    );
    let w = World::new(m, vec![]);
    assert_eq!(w.first_hit(&HOME, &mut Scratch::default()), None);
    // Adjacent links are never tested; links two apart are.
    let pairs: Vec<(&str, &str)> = w.self_pairs().collect();
    assert!(!pairs.contains(&("panda_link3", "panda_link4")));
    assert!(pairs.contains(&("panda_link3", "panda_link5")));
}

#[test]
fn folding_the_wrist_onto_the_forearm_is_a_self_collision() {
    // At q6 = 0 the Panda's flange folds back against link 5.
    let w = World::new(panda_with_hand(), vec![]);
    let mut q = HOME;
    q[5] = 0.0;
    let hit = w
        .first_hit(&q, &mut Scratch::default())
        .expect("self-collision");
    assert!(hit.first.starts_with("panda_link") || hit.second.starts_with("panda_link"));
}

#[test]
fn a_box_around_the_hand_is_hit_and_the_same_box_moved_away_is_not() {
    let m = panda_with_hand();
    let X_BT = m.chain.fk(&HOME);
    let at_hand = box_obstacle("crate", X_BT, Vec3::splat(0.05));
    let away = box_obstacle(
        "crate",
        Pose::from_translation(X_BT.translation + Vec3::new(0.0, 0.6, 0.0)),
        Vec3::splat(0.05),
    );
    let mut s = Scratch::default();
    let hit = World::new(m.clone(), vec![at_hand])
        .first_hit(&HOME, &mut s)
        .expect("the box at the hand");
    assert_eq!(hit.second, "crate");
    assert_eq!(World::new(m, vec![away]).first_hit(&HOME, &mut s), None);
}

#[test]
fn exempting_a_body_lets_it_touch_that_obstacle_only() {
    let m = panda_with_hand();
    let X_BT = m.chain.fk(&HOME);
    let mut w = World::new(m, vec![box_obstacle("crate", X_BT, Vec3::splat(0.05))]);
    let mut s = Scratch::default();
    let hit = w.first_hit(&HOME, &mut s).expect("hit");
    let touching: Vec<usize> = (0..w.model.bodies.len())
        .filter(|&b| {
            let mut one = w.clone();
            for other in 0..one.model.bodies.len() {
                one.set_exempt(other, 0, other != b);
            }
            one.first_hit(&HOME, &mut Scratch::default()).is_some()
        })
        .collect();
    assert!(!touching.is_empty(), "{hit}");
    for b in touching {
        w.set_exempt(b, 0, true);
    }
    assert_eq!(w.first_hit(&HOME, &mut s), None);
}

#[test]
fn a_thin_wall_between_two_free_ends_is_found_on_the_segment() {
    let m = panda_with_hand();
    // Sweep joint 1 from −1 to +1 rad: the hand passes x > 0 at y = 0, where a 2 mm wall
    // stands.
    let mut a = HOME;
    let mut b = HOME;
    a[0] = -1.0;
    b[0] = 1.0;
    let X_BT = m.chain.fk(&HOME);
    let wall = box_obstacle(
        "wall",
        Pose::from_translation(X_BT.translation),
        Vec3::new(0.3, 0.002, 0.3),
    );
    let w = World::new(m, vec![wall]);
    let mut s = Scratch::default();
    assert_eq!(w.first_hit(&a, &mut s), None);
    assert_eq!(w.first_hit(&b, &mut s), None);
    let bound = SweepBound::new(&w.model);
    let (t, hit) = segment_hit(&w, &bound, &a, &b, &Resolution::PLANNING, &mut s)
        .expect("the wall is crossed");
    assert_eq!(hit.second, "wall");
    assert!((0.3..0.7).contains(&t), "crossed at {t}");
}

fn body_corners(w: &World, q: &[f64]) -> Vec<Vec3> {
    let frames = w.model.chain.frames(q);
    w.model
        .bodies
        .iter()
        .flat_map(|b| {
            let X_BF = if b.frame == 0 {
                Pose::IDENTITY
            } else {
                frames[b.frame - 1]
            };
            let X = X_BF * b.X_FS;
            b.shape.compute_local_aabb().vertices().map(move |c| X * c)
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// No body point moves further than the bound says, along the whole segment.
    #[test]
    fn the_sweep_bound_covers_every_body_point(
        a in proptest::collection::vec(-1.5f64..1.5, 7),
        b in proptest::collection::vec(-1.5f64..1.5, 7),
        t in 0.0f64..1.0,
    ) {
        let w = World::new(panda_with_hand(), vec![]);
        let bound = SweepBound::new(&w.model);
        let q_t: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x + t * (y - x)).collect();
        let (pa, pt) = (body_corners(&w, &a), body_corners(&w, &q_t));
        let moved = pa.iter().zip(&pt).map(|(x, y)| (*x - *y).length()).fold(0.0, f64::max);
        prop_assert!(moved <= bound.displacement(&a, &q_t) + 1e-9,
            "moved {moved}, bound {}", bound.displacement(&a, &q_t));
    }
}

/// A segment that planning's grown-body checks pass is free for the true bodies at every
/// point, here sampled 25 times finer (0.2 mm), for 200 seeded random segments with the
/// hand over a table and five objects (some pass, some are blocked: both are counted).
#[test]
fn a_segment_planning_passes_is_free_when_sampled_finely() {
    use rand::{Rng, SeedableRng};
    let w = World::new(panda_with_hand(), graspkit_motion::scenes::tabletop(5, 1));
    let bound = SweepBound::new(&w.model);
    let fine = Resolution {
        max_displacement: 2e-4,
        max_joint_step: 1e-3,
        check: graspkit_motion::Check::Exact,
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let mut s = Scratch::default();
    let (mut passed, mut blocked) = (0, 0);
    while passed + blocked < 200 {
        let a: Vec<f64> = w
            .model
            .chain
            .joints
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        let b: Vec<f64> = a
            .iter()
            .zip(&w.model.chain.joints)
            .map(|(x, j)| (x + rng.random_range(-0.5..0.5)).clamp(j.lower, j.upper))
            .collect();
        let low = w.model.chain.fk(&a).translation.z < 0.3;
        if !low || w.first_hit(&a, &mut s).is_some() {
            continue;
        }
        if segment_hit(&w, &bound, &a, &b, &Resolution::PLANNING, &mut s).is_none() {
            passed += 1;
            assert_eq!(segment_hit(&w, &bound, &a, &b, &fine, &mut s), None);
        } else {
            blocked += 1;
        }
    }
    assert!(
        passed >= 20 && blocked >= 20,
        "{passed} passed, {blocked} blocked"
    );
}

#[test]
fn the_ur_arms_are_capsules_free_upright_and_hit_at_the_flange() {
    use graspkit_robot::ur::{UR5, UR10};
    for dh in [UR5, UR10] {
        let m = ArmModel::ur(&dh);
        assert_eq!(m.bodies.len(), 6);
        // Upright with the flange down (selection's home for the UR arms).
        let home = [
            0.0,
            -std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            -std::f64::consts::FRAC_PI_2,
            -std::f64::consts::FRAC_PI_2,
            0.0,
        ];
        let X_BT = m.chain.fk(&home);
        let w = World::new(m.clone(), vec![]);
        assert_eq!(
            w.first_hit(&home, &mut Scratch::default()),
            None,
            "{}",
            dh.name
        );
        let w = World::new(m, vec![box_obstacle("crate", X_BT, Vec3::splat(0.04))]);
        let hit = w
            .first_hit(&home, &mut Scratch::default())
            .expect("the flange is in the crate");
        assert_eq!(hit.second, "crate");
    }
}
