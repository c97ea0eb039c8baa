//! The relevance filter's invariants.

use graspkit_planner::relevance::{Rank, relevant, sort_best_first};
use graspkit_planner::{Grasp, RelevanceOptions};
use graspkit_spatial::Vec3;
use graspkit_spatial::{Pose, Rotation};
use proptest::prelude::*;
use std::f64::consts::PI;

fn grasp(p: [f64; 3], axis: [f64; 3], angle: f64, epsilon: f64, restart: u64) -> Grasp {
    let a = Vec3::from(axis);
    let rotation = if a.length() > 1e-3 {
        Rotation::from_axis_angle(a.normalize(), angle)
    } else {
        Rotation::IDENTITY
    };
    Grasp {
        X_OG: Pose::from_parts(Vec3::from(p), rotation),
        q: vec![],
        pregrasp_q: vec![],
        contacts: vec![],
        epsilon,
        volume: None,
        energy: None,
        planner: "test",
        seed: 0,
        restart,
    }
}

fn grasps() -> impl Strategy<Value = Vec<Grasp>> {
    prop::collection::vec(
        (
            prop::array::uniform3(-0.02..0.02f64),
            prop::array::uniform3(-1.0..1.0f64),
            0.0..PI,
            0.0..0.3f64,
        ),
        0..40,
    )
    .prop_map(|v| {
        v.into_iter()
            .enumerate()
            .map(|(i, (p, a, t, e))| grasp(p, a, t, e, i as u64))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn kept_grasps_are_distinct_and_every_dropped_one_has_a_better_twin(
        mut gs in grasps(), symmetric in any::<bool>()
    ) {
        let options = RelevanceOptions { half_turn_symmetric: symmetric, ..Default::default() };
        sort_best_first(&mut gs, Rank::Epsilon);
        prop_assert!(gs.windows(2).all(|w| w[0].epsilon >= w[1].epsilon));
        let kept = relevant(&gs, &options);
        for (i, a) in kept.iter().enumerate() {
            prop_assert!(gs.contains(a));
            for b in &kept[i + 1..] {
                prop_assert!(!options.same(&a.X_OG, &b.X_OG));
            }
        }
        for g in &gs {
            prop_assert!(kept.iter().any(|k| k.epsilon >= g.epsilon && options.same(&k.X_OG, &g.X_OG)));
        }
    }

    /// The grid-accelerated filter keeps exactly what comparing with every kept grasp
    /// keeps, for merge distances from none to larger than the whole set.
    #[test]
    fn the_grid_filter_equals_the_exhaustive_one(
        mut gs in grasps(), symmetric in any::<bool>(),
        distance in prop_oneof![Just(0.0), 1e-4..0.05f64, Just(1.0)],
    ) {
        let options = RelevanceOptions { distance, half_turn_symmetric: symmetric, ..Default::default() };
        sort_best_first(&mut gs, Rank::Epsilon);
        let mut exhaustive: Vec<&Grasp> = Vec::new();
        for g in &gs {
            if !exhaustive.iter().any(|k| options.same(&k.X_OG, &g.X_OG)) {
                exhaustive.push(g);
            }
        }
        let kept = relevant(&gs, &options);
        prop_assert_eq!(kept.len(), exhaustive.len());
        for (a, b) in kept.iter().zip(&exhaustive) {
            prop_assert_eq!(a.restart, b.restart);
        }
    }

    #[test]
    fn sameness_is_symmetric(
        a in prop::array::uniform3(-0.01..0.01f64), b in prop::array::uniform3(-0.01..0.01f64),
        ra in prop::array::uniform3(-1.0..1.0f64), rb in prop::array::uniform3(-1.0..1.0f64),
        ta in 0.0..0.6f64, tb in 0.0..0.6f64, symmetric in any::<bool>(),
    ) {
        let options = RelevanceOptions { half_turn_symmetric: symmetric, ..Default::default() };
        let (x, y) = (grasp(a, ra, ta, 0.0, 0).X_OG, grasp(b, rb, tb, 0.0, 1).X_OG);
        prop_assert_eq!(options.same(&x, &y), options.same(&y, &x));
        prop_assert!(options.same(&x, &x));
    }
}

#[test]
fn a_jaw_turned_half_way_about_its_approach_is_the_same_grasp_only_if_symmetric() {
    let a = grasp([0.0; 3], [0.0, 0.0, 1.0], 0.0, 0.1, 0).X_OG;
    let b = grasp([0.0; 3], [0.0, 0.0, 1.0], PI, 0.1, 1).X_OG;
    let jaw = RelevanceOptions {
        half_turn_symmetric: true,
        ..Default::default()
    };
    assert!(jaw.same(&a, &b));
    assert!(!RelevanceOptions::default().same(&a, &b));
    // 15° apart and 8 mm: the same; 25° or 12 mm: not.
    let near = grasp(
        [0.008, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        15f64.to_radians(),
        0.1,
        2,
    )
    .X_OG;
    let turned = grasp([0.0; 3], [1.0, 0.0, 0.0], 25f64.to_radians(), 0.1, 3).X_OG;
    let far = grasp([0.012, 0.0, 0.0], [0.0; 3], 0.0, 0.1, 4).X_OG;
    let d = RelevanceOptions::default();
    assert!(d.same(&a, &near));
    assert!(!d.same(&a, &turned));
    assert!(!d.same(&a, &far));
}

proptest! {
    /// Ranked by energy: ascending energies, grasps without one last, ties by epsilon.
    #[test]
    fn energy_rank_orders_by_energy_then_epsilon(
        raw in prop::collection::vec((prop::option::of(0..6u8), 0..4u8), 0..40)
    ) {
        let mut gs: Vec<Grasp> = raw
            .iter()
            .enumerate()
            .map(|(i, &(e, eps))| {
                let mut g = grasp([0.0; 3], [0.0; 3], 0.0, f64::from(eps) * 0.1, i as u64);
                g.energy = e.map(f64::from);
                g
            })
            .collect();
        sort_best_first(&mut gs, Rank::Energy);
        let key = |g: &Grasp| g.energy.unwrap_or(f64::INFINITY);
        for w in gs.windows(2) {
            prop_assert!(key(&w[0]) <= key(&w[1]));
            if key(&w[0]) == key(&w[1]) {
                prop_assert!(w[0].epsilon >= w[1].epsilon);
                if w[0].epsilon == w[1].epsilon {
                    prop_assert!(w[0].restart < w[1].restart);
                }
            }
        }
    }
}
