//! Analytic cases, invariances, degenerate input and cross-checks of the two exact epsilon
//! implementations (expanding polytope vs full Qhull hull).

use graspkit_quality::*;
use graspkit_spatial::Vec3;
use proptest::prelude::*;

fn tetrahedron_contacts(mu: f64) -> Vec<Contact> {
    let s = 1.0 / 3f64.sqrt();
    [[1., 1., 1.], [1., -1., -1.], [-1., 1., -1.], [-1., -1., 1.]]
        .iter()
        .map(|p| {
            let p = Vec3::from_array(*p) * s;
            Contact::new(p, -p, mu)
        })
        .collect()
}

#[test]
fn tetrahedron_grasp_has_the_published_epsilon() {
    let w = primitive_wrenches(&tetrahedron_contacts(0.5), Vec3::ZERO, 1.0, 8);
    let fast = epsilon_l1(&w);
    let reference = epsilon_l1_qhull(&w);
    assert!((fast - 0.343027).abs() < 5e-7, "fast {fast}");
    assert!(
        (fast - reference).abs() < 1e-9,
        "fast {fast} qhull {reference}"
    );
}

#[test]
fn two_antipodal_contacts_are_rank_5_and_score_zero() {
    let c = [
        Contact::new(Vec3::new(0.04, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0), 0.5),
        Contact::new(Vec3::new(-0.04, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), 0.5),
    ];
    let q = evaluate(&c, Vec3::ZERO, 25.0, 8);
    assert_eq!(q.rank, 5);
    assert_eq!(q.epsilon, 0.0);
    assert!(!q.force_closure);
    assert_eq!(
        epsilon_l1_qhull(&primitive_wrenches(&c, Vec3::ZERO, 25.0, 8)),
        0.0
    );
}

#[test]
fn hypercube_of_wrenches_has_epsilon_one() {
    let w: Vec<Wrench> = (0..64u32)
        .map(|i| std::array::from_fn(|k| if i >> k & 1 == 1 { 1.0 } else { -1.0 }))
        .collect();
    assert!((epsilon_l1(&w) - 1.0).abs() < 1e-12);
    assert!((epsilon_l1_qhull(&w) - 1.0).abs() < 1e-12);
    // Volume of [-1, 1]^6: exact from the merged (`Qt`) hull; the fast volume joggles its
    // input (`QJ`) and measured 2.8e-10 off relative, so it is held to 1e-8.
    assert!((graspkit_quality::qhull_hull::hull_summary(&w).volume - 64.0).abs() < 1e-9);
    assert!((gws_volume(&w) - 64.0).abs() < 1e-8 * 64.0);
}

#[test]
fn cross_polytope_has_epsilon_one_over_root_six() {
    let w: Vec<Wrench> = (0..12)
        .map(|i| {
            std::array::from_fn(|k| {
                if k == i / 2 {
                    if i % 2 == 0 { 1.0 } else { -1.0 }
                } else {
                    0.0
                }
            })
        })
        .collect();
    let expected = 1.0 / 6f64.sqrt();
    assert!((epsilon_l1(&w) - expected).abs() < 1e-12);
    assert!((epsilon_l1_qhull(&w) - expected).abs() < 1e-12);
    // Volume of the 6-D cross-polytope: 2^6 / 6!. Exact from the merged (`Qt`) hull; the
    // fast volume joggles its input (`QJ`) and is held to 1e-8 of it.
    let exact = 64.0 / 720.0;
    assert!((graspkit_quality::qhull_hull::hull_summary(&w).volume - exact).abs() < 1e-12);
    assert!((gws_volume(&w) - exact).abs() < 1e-8 * exact);
}

#[test]
fn degenerate_input_scores_zero_without_error() {
    let one = [Contact::new(
        Vec3::new(0.0, 0.0, 0.05),
        Vec3::new(0.0, 0.0, -1.0),
        0.5,
    )];
    assert_eq!(evaluate(&one, Vec3::ZERO, 20.0, 8).epsilon, 0.0);
    // Zero friction: every wrench is a pure normal force, rank <= 6 but the cone is a ray.
    let frictionless = tetrahedron_contacts(0.0);
    let q = evaluate(&frictionless, Vec3::ZERO, 1.0, 8);
    assert_eq!(q.epsilon, 0.0);
    assert!(!q.force_closure);
    // Coincident contacts.
    let same = vec![one[0]; 4];
    assert_eq!(evaluate(&same, Vec3::ZERO, 20.0, 8).epsilon, 0.0);
    // Fewer than 7 wrenches.
    let w = primitive_wrenches(&tetrahedron_contacts(0.5), Vec3::ZERO, 1.0, 1);
    assert_eq!(w.len(), 4);
    assert_eq!(epsilon_l1(&w), 0.0);
    assert_eq!(epsilon_l1_qhull(&w), 0.0);
    // Non-finite input.
    let mut bad = primitive_wrenches(&tetrahedron_contacts(0.5), Vec3::ZERO, 1.0, 8);
    bad[3][2] = f64::NAN;
    assert_eq!(epsilon_l1(&bad), 0.0);
    assert_eq!(epsilon_l1_qhull(&bad), 0.0);
    assert_eq!(gws_volume(&bad), 0.0);
    assert_eq!(epsilon_l1(&[]), 0.0);
}

#[test]
fn all_contacts_on_one_side_are_not_force_closure() {
    // Three fingers pushing down from above cannot resist an upward pull.
    let c: Vec<Contact> = (0..3)
        .map(|i| {
            let a = i as f64 * 2.0;
            Contact::new(
                Vec3::new(a.cos() * 0.03, a.sin() * 0.03, 0.05),
                Vec3::new(0.0, 0.0, -1.0),
                0.5,
            )
        })
        .collect();
    let w = primitive_wrenches(&c, Vec3::ZERO, 20.0, 8);
    assert_eq!(epsilon_l1(&w), 0.0);
    assert_eq!(epsilon_l1_qhull(&w), 0.0);
    assert!(!force_closure_pretest(&w));
    let lp = force_closure_lp(&w).unwrap();
    assert!(!lp.is_force_closure(0.0));
}

#[test]
fn linear_programming_confirms_the_analytic_cases() {
    let w = primitive_wrenches(&tetrahedron_contacts(0.5), Vec3::ZERO, 1.0, 8);
    let lp = force_closure_lp(&w).unwrap();
    assert_eq!(lp.rank, 6);
    // By symmetry all 32 wrenches can carry the same weight: the margin is 1/32.
    assert!((lp.margin.unwrap() - 1.0 / 32.0).abs() < 1e-7, "{lp:?}");
    let pinch = [
        Contact::new(Vec3::new(0.04, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0), 0.5),
        Contact::new(Vec3::new(-0.04, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), 0.5),
    ];
    let lp = force_closure_lp(&primitive_wrenches(&pinch, Vec3::ZERO, 25.0, 8)).unwrap();
    assert_eq!(lp.rank, 5);
    assert!(!lp.is_force_closure(0.0));
}

#[test]
fn l_infinity_epsilon_agrees_with_the_hull_of_the_minkowski_points() {
    for contacts in [
        tetrahedron_contacts(0.5),
        tetrahedron_contacts(0.3)[..3].to_vec(),
    ] {
        let w = primitive_wrenches(&contacts, Vec3::ZERO, 1.0, 6);
        let groups: Vec<&[Wrench]> = w.chunks(6).collect();
        let fast = epsilon_linf(&groups);
        let reference = epsilon_l1_qhull(&minkowski_points(&groups));
        assert!(
            (fast - reference).abs() < 1e-9,
            "fast {fast} reference {reference}"
        );
        // Allowing every contact a unit force can only enlarge the set.
        assert!(fast >= epsilon_l1(&w) - 1e-12);
    }
}

#[test]
fn qhull_is_safe_from_many_threads() {
    use rayon::prelude::*;
    let w = primitive_wrenches(&tetrahedron_contacts(0.5), Vec3::ZERO, 1.0, 8);
    let expected = epsilon_l1_qhull(&w);
    let results: Vec<f64> = (0..64)
        .into_par_iter()
        .map(|_| epsilon_l1_qhull(&w))
        .collect();
    assert!(results.iter().all(|&e| e == expected));
}

fn unit(v: [f64; 3]) -> Option<Vec3> {
    let v = Vec3::from_array(v);
    (v.length() > 1e-3).then(|| v.normalize())
}

/// Random grasps: 2–6 contacts on a sphere of radius 0.05 m with normals roughly toward the
/// centre (perturbed), random mu, 4–10 edges.
fn grasp_strategy() -> impl Strategy<Value = (Vec<Contact>, f64, usize)> {
    let contact = (
        prop::array::uniform3(-1.0f64..1.0),
        prop::array::uniform3(-0.4f64..0.4),
        0.1f64..1.0,
    )
        .prop_filter_map("direction", |(d, perturb, mu)| {
            let d = unit(d)?;
            let n = unit((-d + Vec3::from_array(perturb)).to_array())?;
            Some(Contact::new(d * 0.05, n, mu))
        });
    (
        prop::collection::vec(contact, 2..=6),
        5.0f64..40.0,
        4usize..=10,
    )
}

fn support(w: &[Wrench], u: &Wrench) -> f64 {
    w.iter()
        .map(|x| (0..6).map(|k| x[k] * u[k]).sum::<f64>())
        .fold(f64::NEG_INFINITY, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn fast_epsilon_matches_the_full_hull((contacts, scale, edges) in grasp_strategy()) {
        let w = primitive_wrenches(&contacts, Vec3::ZERO, scale, edges);
        let fast = epsilon_l1(&w);
        let reference = epsilon_l1_qhull(&w);
        prop_assert!((fast - reference).abs() < 1e-9, "fast {} qhull {}", fast, reference);
        // The pre-test never rejects a force-closure grasp.
        if fast > 0.0 {
            prop_assert!(force_closure_pretest(&w));
        }
    }

    #[test]
    fn linear_programming_agrees_on_force_closure((contacts, scale, edges) in grasp_strategy()) {
        // An independent method: positive spanning by LP (microlp), no hull involved.
        let w = primitive_wrenches(&contacts, Vec3::ZERO, scale, edges);
        let eps = epsilon_l1(&w);
        let lp = force_closure_lp(&w).expect("the LP solves");
        // Away from the boundary the two verdicts must agree; right at it (tiny epsilon or
        // margin) either answer is within tolerance.
        if eps > 1e-6 {
            prop_assert!(lp.is_force_closure(0.0), "epsilon {} but LP {:?}", eps, lp);
        }
        if lp.is_force_closure(1e-6) {
            prop_assert!(eps > 0.0, "LP {:?} but epsilon 0", lp);
        }
        if lp.margin.is_none() || lp.rank < 6 {
            prop_assert_eq!(eps, 0.0);
        }
    }

    #[test]
    fn sampled_support_function_bounds_epsilon_from_above(
        (contacts, scale, edges) in grasp_strategy(),
        dirs in prop::collection::vec(prop::array::uniform6(-1.0f64..1.0), 200),
    ) {
        // The ball of radius epsilon is inside the hull iff h(u) >= epsilon for every unit u.
        let w = primitive_wrenches(&contacts, Vec3::ZERO, scale, edges);
        let eps = epsilon_l1(&w);
        prop_assume!(eps > 0.0);
        let mut sampled_min = f64::INFINITY;
        for d in dirs {
            let l = d.iter().map(|x| x * x).sum::<f64>().sqrt();
            if l < 1e-3 { continue; }
            let u = d.map(|x| x / l);
            let h = support(&w, &u);
            prop_assert!(h >= eps - 1e-12);
            sampled_min = sampled_min.min(h);
        }
        // Sampling converges from above: never below, and bounded by the largest wrench.
        prop_assert!(sampled_min >= eps - 1e-12);
    }

    #[test]
    fn epsilon_is_invariant_under_translation_and_rho_scaling(
        (contacts, scale, edges) in grasp_strategy(),
        shift in prop::array::uniform3(-1.0f64..1.0),
        k in 0.1f64..10.0,
    ) {
        let w = primitive_wrenches(&contacts, Vec3::ZERO, scale, edges);
        let e = epsilon_l1(&w);
        let t = Vec3::from_array(shift);
        let moved: Vec<Contact> = contacts.iter().map(|c| Contact { point: c.point + t, ..*c }).collect();
        let e_moved = epsilon_l1(&primitive_wrenches(&moved, t, scale, edges));
        prop_assert!((e - e_moved).abs() < 1e-9, "{} vs {}", e, e_moved);
        // Scale the object (and so rho) by k: torque scale 1/rho shrinks by k.
        let grown: Vec<Contact> = contacts.iter().map(|c| Contact { point: c.point * k, ..*c }).collect();
        let e_grown = epsilon_l1(&primitive_wrenches(&grown, Vec3::ZERO, scale / k, edges));
        prop_assert!((e - e_grown).abs() < 1e-9, "{} vs {}", e, e_grown);
    }

    #[test]
    fn random_point_sets_agree_with_qhull(
        pts in prop::collection::vec(prop::array::uniform6(-1.0f64..1.0), 7..60),
        offset in prop::array::uniform6(-0.3f64..0.3),
    ) {
        let w: Vec<Wrench> = pts.iter().map(|p| std::array::from_fn(|k| p[k] + offset[k])).collect();
        let fast = epsilon_l1(&w);
        let reference = epsilon_l1_qhull(&w);
        prop_assert!((fast - reference).abs() < 1e-9, "fast {} qhull {}", fast, reference);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]
    #[test]
    fn joggled_volume_matches_the_merged_hull(
        pts in prop::collection::vec(prop::array::uniform6(-1.0..1.0f64), 10..40),
    ) {
        let exact = graspkit_quality::qhull_hull::hull_summary(&pts).volume;
        let fast = gws_volume(&pts);
        prop_assert!((exact - fast).abs() <= 1e-8 * exact.max(1e-12), "{exact} vs {fast}");
    }
}
