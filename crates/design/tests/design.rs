//! Module bounds and the enumeration order of the design search.

use graspkit_design::modular::{BaseType, ModuleSpec};
use graspkit_design::*;
use proptest::prelude::*;
use std::collections::BTreeSet;

#[test]
fn y1_bounds() {
    // m g l / 2 = 0.06 × 9.80665 × 0.08 / 2 = 0.02353 N·m; 1.5 / that = 63.7; √ = 7.98.
    assert_eq!(modules_per_finger_max(&ModuleSpec::Y1), 7);
    // The paper's Eq. 1 on a 10 cm enclosing radius with 80 mm modules.
    assert_eq!(modules_per_finger_min(0.10, 0.08), 2);
    assert_eq!(modules_per_finger_min(0.08, 0.08), 1);
    assert_eq!(modules_per_finger_min(0.0, 0.08), 1);
    assert_eq!(modules_per_finger(2, 7, None), 2);
    assert_eq!(modules_per_finger(9, 7, None), 7);
    assert_eq!(modules_per_finger(2, 7, Some(4)), 4);
    // A servo too weak for even one module still allows one (the search starts there).
    let weak = ModuleSpec {
        torque_limit: 0.001,
        ..ModuleSpec::Y1
    };
    assert_eq!(modules_per_finger_max(&weak), 1);
}

#[test]
fn the_first_configurations_follow_the_paper() {
    let got: Vec<(Vec<usize>, BaseType)> = (1..=4)
        .flat_map(|m| configurations(m, 2))
        .map(|c| (c.fingers, c.base))
        .collect();
    use BaseType::*;
    let want: Vec<(Vec<usize>, BaseType)> = vec![
        (vec![1], Linear),
        (vec![2], Linear),
        (vec![1, 1], Linear),
        (vec![1, 1], Circular),
        (vec![2, 1], Linear),
        (vec![2, 1], Circular),
        (vec![1, 1, 1], Linear),
        (vec![1, 1, 1], Circular),
        (vec![1, 1, 1], Opposable),
        (vec![2, 2], Linear),
        (vec![2, 2], Circular),
        (vec![2, 1, 1], Linear),
        (vec![2, 1, 1], Circular),
        (vec![2, 1, 1], Opposable),
        (vec![2, 1, 1], Thumb),
        (vec![1, 1, 1, 1], Linear),
        (vec![1, 1, 1, 1], Circular),
        (vec![1, 1, 1, 1], Opposable),
        (vec![1, 1, 1, 1], Thumb),
    ];
    assert_eq!(got, want);
}

/// Every multiset of f parts in 1..=cap summing to m, by brute force.
fn brute(m: usize, f: usize, cap: usize) -> BTreeSet<Vec<usize>> {
    let mut out = BTreeSet::new();
    let mut idx = vec![1usize; f];
    loop {
        if idx.iter().sum::<usize>() == m {
            let mut p = idx.clone();
            p.sort_unstable_by(|a, b| b.cmp(a));
            out.insert(p);
        }
        let mut k = 0;
        loop {
            if k == f {
                return out;
            }
            idx[k] += 1;
            if idx[k] <= cap {
                break;
            }
            idx[k] = 1;
            k += 1;
        }
    }
}

proptest! {
    #[test]
    fn partitions_are_all_the_multisets_once(m in 1usize..11, f in 1usize..6, cap in 1usize..6) {
        let ps = partitions(m, f, cap);
        let set: BTreeSet<Vec<usize>> = ps.iter().cloned().collect();
        prop_assert_eq!(set.len(), ps.len(), "duplicates");
        prop_assert_eq!(set, brute(m, f, cap));
        // Decreasing lexicographic order.
        prop_assert!(ps.windows(2).all(|w| w[0] > w[1]));
    }

    #[test]
    fn configurations_never_exceed_the_finger_bound(m in 1usize..10, cap in 1usize..5) {
        for c in configurations(m, cap) {
            prop_assert_eq!(c.fingers.iter().sum::<usize>(), m);
            prop_assert!(c.fingers.iter().all(|&x| (1..=cap).contains(&x)));
            prop_assert!(c.fingers.len() >= m.div_ceil(cap));
        }
    }
}

#[test]
fn every_enumerated_configuration_builds_a_gripper() {
    use graspkit_design::modular::{ModularDescription, modular};
    for m in 1..=6 {
        for c in configurations(m, 3) {
            let desc = ModularDescription {
                base: c.base,
                fingers: c.fingers.clone(),
                module: ModuleSpec::Y1,
                orientations: c.orientations.clone(),
            };
            let g = modular(&desc).unwrap_or_else(|e| panic!("{c:?}: {e}"));
            let moving = g
                .joints()
                .iter()
                .filter(|j| j.kind == graspkit_gripper::JointKind::Revolute)
                .count();
            assert_eq!(moving, m, "{c:?}: one joint per module");
        }
    }
}

fn sphere() -> graspkit_planner::PlanObject {
    graspkit_planner::PlanObject::new("ball", graspkit_geometry::shapes::sphere(0.04, 32, 16))
}

#[test]
fn a_ball_gets_a_gripper_that_reaches_the_desired_quality() {
    let objects = [sphere()];
    let options = DesignOptions::default();
    let r = design(&objects, &options);
    let found = r.found.clone().expect("a configuration");
    assert!(found.epsilon >= 0.1, "{found:?}");
    // Every configuration tried before it fell short, and the search went in order.
    let (last, before) = r.trials.split_last().unwrap();
    assert_eq!(last.configuration, found.configuration);
    assert_eq!(last.epsilon, found.epsilon);
    // The quality is that of the grasp reported with it.
    let grasp = found.grasps[0].as_ref().expect("a grasp");
    assert_eq!(grasp.epsilon, found.epsilon);
    assert_eq!(grasp.q.len(), found.configuration.modules());
    assert!(before.iter().all(|t| t.epsilon < 0.1));
    let totals: Vec<usize> = r
        .trials
        .iter()
        .map(|t| t.configuration.fingers.iter().sum())
        .collect();
    assert!(totals.windows(2).all(|w| w[0] <= w[1]));
    // One finger cannot hold a ball: force closure needs at least two.
    assert!(found.configuration.fingers.len() >= 2);
    assert_eq!(r.modules_per_finger_min, 1);
    assert_eq!(r.modules_per_finger_max, 7);
    // The same answer on one thread.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let again = pool.install(|| design(&objects, &options));
    assert_eq!(summary(&again), summary(&r));
}

/// What must not depend on timing or threads: each trial's configuration, place, quality
/// and best grasp.
fn summary(r: &DesignResult) -> Vec<String> {
    r.trials
        .iter()
        .map(|t| {
            let grasps: Vec<String> = t
                .grasps
                .iter()
                .map(|g| {
                    g.as_ref()
                        .map_or("none".into(), |g| format!("{:?} {:?}", g.X_OG, g.q))
                })
                .collect();
            format!(
                "{} {} {:?} {} {:?} {:?} {grasps:?}",
                t.iteration,
                t.step,
                t.configuration.fingers,
                t.configuration.base.as_str(),
                t.configuration.orientations,
                t.epsilon
            )
        })
        .collect()
}

/// Fingers, base and assembly of a configuration.
type Row = (Vec<usize>, &'static str, Vec<Vec<f64>>);

#[test]
fn restricting_bases_and_adding_twists() {
    use std::f64::consts::FRAC_PI_2;
    let all: Vec<Configuration> = configurations_among(
        4,
        2,
        &[BaseType::Circular, BaseType::Opposable],
        &[0.0, FRAC_PI_2],
    )
    .collect();
    assert!(all.iter().all(|c| c.base != BaseType::Linear));
    // [2, 2] circular: each finger's second module at 0° or 90° (4 assemblies, fewest
    // turned first); [2, 1, 1] circular, opposable ×2; [1, 1, 1, 1] circular, opposable
    // once each (single-module fingers have nothing to turn).
    let got: Vec<Row> = all
        .iter()
        .map(|c| (c.fingers.clone(), c.base.as_str(), c.orientations.clone()))
        .collect();
    let q = FRAC_PI_2;
    let e: Vec<f64> = vec![];
    let want: Vec<Row> = vec![
        (vec![2, 2], "circular", vec![vec![0.0], vec![0.0]]),
        (vec![2, 2], "circular", vec![vec![0.0], vec![q]]),
        (vec![2, 2], "circular", vec![vec![q], vec![0.0]]),
        (vec![2, 2], "circular", vec![vec![q], vec![q]]),
        (
            vec![2, 1, 1],
            "circular",
            vec![vec![0.0], e.clone(), e.clone()],
        ),
        (
            vec![2, 1, 1],
            "circular",
            vec![vec![q], e.clone(), e.clone()],
        ),
        (
            vec![2, 1, 1],
            "opposable",
            vec![vec![0.0], e.clone(), e.clone()],
        ),
        (
            vec![2, 1, 1],
            "opposable",
            vec![vec![q], e.clone(), e.clone()],
        ),
        (vec![1, 1, 1, 1], "circular", vec![e.clone(); 4]),
        (vec![1, 1, 1, 1], "opposable", vec![e.clone(); 4]),
    ];
    assert_eq!(got, want);
    // The default enumeration is the all-bases, parallel-assembly one.
    let default: Vec<Configuration> = configurations(5, 3).collect();
    let among: Vec<Configuration> = configurations_among(5, 3, &BaseType::ALL, &[0.0]).collect();
    assert_eq!(default, among);
}

fn small_box() -> graspkit_planner::PlanObject {
    graspkit_planner::PlanObject::new(
        "box",
        graspkit_geometry::shapes::cuboid(graspkit_spatial::Vec3::new(0.06, 0.05, 0.08)),
    )
}

#[test]
fn a_set_of_objects_needs_a_gripper_good_for_each() {
    let options = DesignOptions::default();
    let ball = design(&[sphere()], &options);
    let both = design(&[sphere(), small_box()], &options);
    let f = both.found.as_ref().expect("a design for both");
    // Its quality is the worse object's, and each object's grasp reaches Q_desired.
    let eps: Vec<f64> = f
        .grasps
        .iter()
        .map(|g| g.as_ref().unwrap().epsilon)
        .collect();
    assert_eq!(f.epsilon, eps[0].min(eps[1]));
    assert!(eps.iter().all(|&e| e >= options.q_desired), "{eps:?}");
    // The ball is planned with the same seeds in both searches, so the pair's design can
    // come no earlier than the ball's alone.
    assert!(both.trials.len() >= ball.trials.len());
    for (a, b) in ball.trials.iter().zip(&both.trials) {
        assert_eq!(a.configuration, b.configuration);
        assert!(b.epsilon <= a.epsilon);
    }
}

#[test]
fn the_annealing_planner_designs_too() {
    let options = DesignOptions {
        planner: DesignPlanner::Annealing {
            restarts: 4,
            steps: 1500,
        },
        ..DesignOptions::default()
    };
    let r = design(&[sphere()], &options);
    let f = r.found.as_ref().expect("SA finds a design for the ball");
    assert!(f.epsilon >= 0.1);
    assert!(f.configuration.fingers.len() >= 2);
    let g = f.grasps[0].as_ref().unwrap();
    assert_eq!(g.planner, "sa");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(
        summary(&pool.install(|| design(&[sphere()], &options))),
        summary(&r)
    );
}

#[test]
fn a_twisted_assembly_is_a_free_parameter_of_the_search() {
    let options = DesignOptions {
        twists: vec![0.0, std::f64::consts::FRAC_PI_2],
        max_modules_per_finger: Some(2),
        max_modules: 4,
        q_desired: 10.0, // unreachable: see every configuration up to 4 modules
        ..DesignOptions::default()
    };
    let r = design(&[sphere()], &options);
    assert!(r.found.is_none());
    let twisted = r
        .trials
        .iter()
        .filter(|t| t.configuration.twisted())
        .count();
    // One module to turn: [2], [2, 1] ×2 bases, [2, 1, 1] ×4 — one twisted assembly each;
    // [2, 2] ×2 bases: three each (either finger's second module or both): 13.
    assert_eq!(twisted, 13);
    assert!(
        r.trials
            .iter()
            .all(|t| t.epsilon.is_finite() && t.epsilon >= 0.0)
    );
}

#[test]
fn the_papers_f_min_example() {
    // m = 3, M = 3: one finger of three modules is allowed (f_min = 1) ...
    let three: Vec<Vec<usize>> = configurations(3, 3).map(|c| c.fingers).collect();
    assert_eq!(three.first(), Some(&vec![3]));
    // ... m = 4: f_min = 2, so no single finger of four modules is generated.
    let four: Vec<Vec<usize>> = configurations(4, 3).map(|c| c.fingers).collect();
    assert!(four.iter().all(|f| f.len() >= 2), "{four:?}");
    assert_eq!(four.first(), Some(&vec![3, 1]));
}

#[test]
fn partition_counts_match_the_partition_numbers() {
    // p(n), the number of partitions of n (OEIS A000041), from all finger counts with no cap.
    let p = [1usize, 1, 2, 3, 5, 7, 11, 15, 22, 30, 42, 56, 77, 101, 135];
    for (n, &want) in p.iter().enumerate().skip(1) {
        let got: usize = (1..=n).map(|f| partitions(n, f, n).len()).sum();
        assert_eq!(got, want, "p({n})");
    }
    // Partitions of 10 into exactly 3 parts: 8.
    assert_eq!(partitions(10, 3, 10).len(), 8);
}

#[test]
fn base_layouts_per_finger_count() {
    use graspkit_design::enumerate::bases;
    assert_eq!(bases(1), &[BaseType::Linear]);
    assert_eq!(bases(2), &[BaseType::Linear, BaseType::Circular]);
    let all = [
        BaseType::Linear,
        BaseType::Circular,
        BaseType::Opposable,
        BaseType::Thumb,
    ];
    assert_eq!(bases(3), &all);
    assert_eq!(bases(5), &all);
}

#[test]
fn a_budget_too_small_ends_with_the_best_found() {
    let objects = [sphere()];
    let options = DesignOptions {
        max_modules: 2,
        ..DesignOptions::default()
    };
    let r = design(&objects, &options);
    assert!(r.found.is_none());
    // M = 1 for this ball (R < l): m = 1 gives [1]; m = 2 gives [1, 1] linear and circular.
    assert_eq!(r.modules_per_finger, 1);
    assert_eq!(r.trials.len(), 3);
    let best = r.best().unwrap();
    assert!(r.trials.iter().all(|t| t.epsilon <= best.epsilon));
}

/// The modular-grasping paper's ketchup bottle: a cylinder 60 mm across and 200 mm tall.
fn ketchup() -> graspkit_planner::PlanObject {
    graspkit_planner::PlanObject::new(
        "ketchup",
        graspkit_geometry::shapes::cylinder(0.03, 0.2, 64),
    )
}

/// Regression (issue 18): the base plate took no part in a grasp (the plate was the
/// finger's footprint, and a link no joint moves was never a contact), so every single
/// finger scored Q = 0 and the ketchup run went on to m = 5. The paper's Table I stops at
/// m = 3 with one finger of three modules wrapping the bottle against the plate.
#[test]
fn one_finger_wraps_the_ketchup_bottle_against_its_base_plate_as_in_table_1() {
    // Table I's single fingers: {1} 0.0011, {2} 0.0028, {3} 0.127. Before the plates took
    // part in the grasp, every single finger scored 0.
    let objects = [ketchup()];
    let options = DesignOptions {
        max_modules_per_finger: Some(3),
        max_modules: 3,
        poses: 200,
        bases: vec![BaseType::Linear],
        q_desired: 1.0,
        ..DesignOptions::default()
    };
    let r = design(&objects, &options);
    let single = |n: usize| {
        r.trials
            .iter()
            .find(|t| t.configuration.fingers == [n])
            .unwrap()
    };
    let q: Vec<f64> = (1..=3).map(|n| single(n).epsilon).collect();
    // Each module added wraps more of the bottle (one module rarely reaches force closure
    // at all: the paper's 0.0011), and three close it against the plate.
    assert!(q[0] < q[1] && q[1] < q[2] && q[1] > 0.0, "{q:?}");
    assert!(q[2] > 0.05, "{q:?}");
    let grasp = single(3).grasps[0].as_ref().unwrap();
    assert!(
        grasp.contacts.iter().any(|c| c.link == 0),
        "the plate (link 0) holds the bottle: {:?}",
        grasp.contacts
    );
    // Two fingers of one module each already reach force closure, as in the paper.
    let pair = r
        .trials
        .iter()
        .find(|t| t.configuration.fingers == [1, 1])
        .unwrap();
    assert!(pair.epsilon > 0.0, "{}", pair.epsilon);
}

#[test]
fn a_stopped_search_returns_what_it_evaluated() {
    let options = DesignOptions {
        max_modules_per_finger: Some(2),
        max_modules: 4,
        q_desired: 10.0, // unreachable: the full search sees every configuration
        ..DesignOptions::default()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let full = pool.install(|| design(&[sphere()], &options));
    assert!(!full.interrupted);
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let progress = |_: DesignProgress| {
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    };
    // Stop once anything has been evaluated: the first batch runs, the one-module
    // iteration's single configuration ({1} on the linear base).
    let stop = || calls.load(std::sync::atomic::Ordering::Relaxed) > 0;
    let r = pool.install(|| design_until(&[sphere()], &options, &progress, &stop));
    assert!(r.interrupted && r.found.is_none());
    assert_eq!(r.trials.len(), 1);
    assert!(full.trials.len() > 10);
    // The trials it has are the full search's first ones.
    for (a, b) in r.trials.iter().zip(&full.trials) {
        assert_eq!(a.configuration, b.configuration);
        assert_eq!(a.epsilon, b.epsilon);
    }
}

/// With the rays along the principal axes, one finger wraps the bottle against the plate
/// whatever the seed: Table I's {3} (the paper's 0.127) reached every time, where the
/// random rays alone give 0.0655 at seed 1 and spread between seeds.
#[test]
fn axis_rays_find_the_single_finger_wrap_for_every_seed() {
    // The built-in bottle (`graspkit design --object ketchup`), shoulder and neck included.
    let object = graspkit_planner::PlanObject::new(
        "ketchup",
        graspkit_geometry::household::Household::Ketchup.mesh(),
    );
    let three = Configuration {
        fingers: vec![3],
        base: BaseType::Linear,
        orientations: vec![vec![0.0, 0.0]],
    };
    let g = gripper_of(&three, &ModuleSpec::Y1).unwrap();
    let with = |seed: u64, axis_rays: bool| {
        let options = DesignOptions {
            axis_rays,
            ..DesignOptions::default()
        };
        best_sampled_grasp(&g, &object, &options, seed).map_or(0.0, |b| b.epsilon)
    };
    let q: Vec<f64> = (1..=3).map(|seed| with(seed, true)).collect();
    assert!(q.iter().all(|&e| e == q[0] && e >= 0.1), "{q:?}");
    // Within 5 % of the paper's 0.127 (the module's 80 mm and the plate's size are read off
    // its figures; its exact geometry is not given).
    assert!((q[0] - 0.127).abs() < 0.05 * 0.127, "{q:?}");
    // The random rays alone, at the default 50 poses, do not enter the wrap.
    assert!(with(1, false) < 0.1);
}

#[test]
fn the_axis_rays_run_along_the_principal_axes() {
    let object = ketchup();
    let rays = axis_rays(&object);
    assert_eq!(rays.len(), 72);
    let axes = object.axes.axes;
    for r in &rays {
        assert!((r.dir.length() - 1.0).abs() < 1e-12);
        assert!(
            axes.iter().any(|a| r.dir.dot(*a).abs() > 1.0 - 1e-12),
            "{r:?}"
        );
        // Aimed through the centroid or half the half extent (at most 100 mm) beside it.
        let off = r.aim - object.axes.centroid;
        assert!(
            off.dot(r.dir).abs() < 1e-12 && off.length() <= 0.05 + 1e-12,
            "{r:?}"
        );
        assert_eq!(r.closing, 0.0);
    }
}
