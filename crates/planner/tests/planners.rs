//! The planners on analytic objects: geometry of what they return, determinism, and the
//! grasp families the paper methods are known for.

use graspkit_geometry::{Mesh, shapes};
use graspkit_gripper::{Gripper, builtin};
use graspkit_mechanics::collision::in_collision;
use graspkit_planner::annealing::{Annealing, AnnealingOptions};
use graspkit_planner::antipodal::{Antipodal, AntipodalOptions};
use graspkit_planner::normal_constrained::{NormalConstrained, NormalOptions};
use graspkit_planner::*;
use graspkit_spatial::Vec3;
use std::collections::BTreeSet;

fn setup(mesh: Mesh, gripper: &str) -> (PlanObject, Gripper) {
    (
        PlanObject::new("test", mesh),
        builtin::builtin(gripper).unwrap(),
    )
}

/// At most 20 grasps back: their wrench-space volumes (Qhull) dominate a small run.
fn budget(restarts: u64) -> Budget {
    Budget {
        restarts,
        grasps: Some(20),
        time_limit: None,
        keep_without_force_closure: false,
        min_epsilon: 0.0,
        rank: Rank::Epsilon,
    }
}

/// The planning context of `object` for `g`'s contact set `set` (μ 0.5, 8 cone edges).
fn context<'a>(object: &'a PlanObject, g: &'a Gripper, set: &str) -> PlanContext<'a> {
    PlanContext::new(
        object,
        g,
        object.frame(0.5, 8),
        &ContactChoice::Set(set.into()),
    )
    .unwrap()
}

fn run(
    planner: &dyn Planner,
    object: &PlanObject,
    g: &Gripper,
    set: &str,
    restarts: u64,
    threads: usize,
) -> PlanReport {
    let ctx = context(object, g, set);
    let relevance = RelevanceOptions {
        half_turn_symmetric: g.max_jaw_opening().is_some(),
        ..Default::default()
    };
    // The plan runs on the caller's pool: one of `threads` threads.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| plan(planner, &ctx, &budget(restarts), 7, &relevance, &|_| {}))
}

fn antipodal() -> Antipodal {
    Antipodal {
        options: AntipodalOptions::default(),
    }
}

#[test]
fn antipodal_grasps_on_a_box_span_two_opposite_faces() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)), "robotiq-2f85");
    let report = run(&antipodal(), &object, &g, "pinch", 16, 2);
    assert!(report.grasps.len() >= 10, "{} grasps", report.grasps.len());
    for gr in &report.grasps {
        // Jaws at a face-to-face width of the box (only 60 and 50 mm fit the 85 mm jaw).
        let width = g.jaw_opening(&gr.q).unwrap();
        assert!(
            (width - 0.05).abs() < 5e-4 || (width - 0.06).abs() < 5e-4,
            "width {width}"
        );
        // Both fingers touch (and the palm, where a sample left it within the contact
        // tolerance of the box); the open gripper at the grasp pose is free.
        let palm = |l: usize| g.is_fixed_to_root(l);
        let fingers: BTreeSet<usize> = gr
            .contacts
            .iter()
            .map(|c| c.link)
            .filter(|&l| !palm(l))
            .collect();
        assert_eq!(fingers.len(), 2, "{fingers:?}");
        assert!(!in_collision(&g, &gr.X_OG, &gr.pregrasp_q, &object.query));
        // Closing axis y of G along a box axis: the fingers' contact normals are ±y of G,
        // the palm's +z.
        let y = gr.X_OG.rotation * Vec3::Y;
        let z = gr.X_OG.rotation * Vec3::Z;
        for c in &gr.contacts {
            let axis = if palm(c.link) { z } else { y };
            assert!(c.normal.dot(axis).abs() > 1.0 - 1e-6, "{c:?}");
        }
        assert!(gr.epsilon > 0.0 && gr.volume.is_some_and(|v| v > 0.0));
    }
    // Best first.
    assert!(
        report
            .grasps
            .windows(2)
            .all(|w| w[0].epsilon >= w[1].epsilon)
    );
}

#[test]
fn a_box_wider_than_the_jaws_gives_nothing() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.2, 0.2, 0.2)), "robotiq-2f85");
    let report = run(&antipodal(), &object, &g, "pinch", 8, 1);
    assert!(report.grasps.is_empty());
    assert_eq!(report.candidates, 0);
}

#[test]
fn the_same_seed_gives_the_same_grasps_on_one_or_two_threads() {
    let (object, g) = setup(shapes::bottle(Default::default(), 48, 8), "robotiq-2f85");
    let one = run(&antipodal(), &object, &g, "pinch", 20, 1);
    let two = run(&antipodal(), &object, &g, "pinch", 20, 2);
    assert!(!one.grasps.is_empty());
    assert_eq!(one.grasps, two.grasps);
    let sa = Annealing {
        options: AnnealingOptions {
            steps: 600,
            ..Default::default()
        },
    };
    let one = run(&sa, &object, &g, "pinch", 4, 1);
    let two = run(&sa, &object, &g, "pinch", 4, 2);
    assert_eq!(one.grasps, two.grasps);
    assert_eq!(one.candidates, two.candidates);
    // And the grasp files are byte-identical.
    let ctx_frame = object.frame(0.5, 8);
    let text = |r: &PlanReport| {
        records::grasp_file(&object, "bottle.stl", 1.0, &g, &ctx_frame, &r.grasps)
            .to_text(graspkit_grasp_file::Syntax::Json)
    };
    assert_eq!(text(&one), text(&two));
}

#[test]
fn annealing_with_the_barrett_hand_finds_force_closure_on_a_sphere_a_box_and_a_cup() {
    let sa = Annealing {
        options: AnnealingOptions::default(),
    };
    // The cup is the hard one (fingertips on its wall): it gets more restarts.
    for (name, mesh, restarts) in [
        ("sphere", shapes::sphere(0.035, 32, 16), 8),
        ("box", shapes::cuboid(Vec3::new(0.06, 0.05, 0.08)), 8),
        ("cup", shapes::cup(0.04, 0.1, 0.005, 32), 32),
    ] {
        let (object, g) = setup(mesh, "barrett");
        let report = run(&sa, &object, &g, "pinch", restarts, 2);
        assert!(report.force_closure > 0, "{name}: no force closure");
        for gr in &report.grasps {
            assert!(gr.epsilon > 0.0);
            assert!(gr.energy.is_some());
        }
    }
}

#[test]
fn velvet_pinch_and_envelope_grasp_with_different_links() {
    let (object, g) = setup(shapes::sphere(0.035, 32, 16), "velvet");
    let planner = NormalConstrained {
        options: NormalOptions::default(),
    };
    let families = |set: &str| {
        let ctx = PlanContext::new(
            &object,
            &g,
            object.frame(0.5, 8),
            &ContactChoice::Set(set.into()),
        )
        .unwrap();
        let report = plan(
            &planner,
            &ctx,
            &Budget {
                keep_without_force_closure: true,
                min_epsilon: 0.0,
                rank: Rank::Epsilon,
                ..budget(24)
            },
            3,
            &RelevanceOptions::default(),
            &|_| {},
        );
        assert!(!report.grasps.is_empty(), "{set}: nothing feasible");
        report
            .grasps
            .iter()
            .flat_map(|gr| gr.contacts.iter().map(|c| g.links()[c.link].name.clone()))
            .collect::<BTreeSet<String>>()
    };
    let pinch = families("pinch");
    let envelope = families("envelope");
    assert!(pinch.iter().all(|l| l.ends_with("distal")), "{pinch:?}");
    assert!(
        envelope.iter().any(|l| l.ends_with("proximal")),
        "{envelope:?}"
    );
    assert_ne!(pinch, envelope);
}

#[test]
fn a_grasp_count_stops_the_run_early_and_truncates() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)), "robotiq-2f85");
    let ctx = context(&object, &g, "pinch");
    let report = plan(
        &antipodal(),
        &ctx,
        &Budget {
            grasps: Some(3),
            ..budget(1000)
        },
        1,
        &RelevanceOptions::default(),
        &|_| {},
    );
    assert_eq!(report.stop, StopReason::EnoughGrasps);
    assert_eq!(report.grasps.len(), 3);
    assert!(report.restarts < 1000 && report.restarts.is_multiple_of(driver::BATCH));
}

#[test]
fn an_unknown_contact_set_is_named() {
    let (object, g) = setup(shapes::sphere(0.03, 16, 8), "velvet");
    let e = PlanContext::new(
        &object,
        &g,
        object.frame(0.5, 8),
        &ContactChoice::Set("thumb".into()),
    )
    .err()
    .unwrap();
    assert_eq!(
        e,
        PlannerError::UnknownContactSet {
            gripper: "velvet".into(),
            set: "thumb".into(),
            known: vec!["pinch".into(), "envelope".into()],
        }
    );
    assert_eq!(
        e.to_string(),
        "velvet has no contact set 'thumb' (it has: pinch, envelope)"
    );
}

/// A scan-like bottle: 0.3 mm of vertex noise and one triangle in 50 missing (holes), so
/// the mesh is open and its normals are rough.
fn scanned_bottle() -> Mesh {
    use rand::{Rng, SeedableRng};
    let clean = shapes::bottle(Default::default(), 96, 40);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let vertices: Vec<Vec3> = clean
        .vertices()
        .iter()
        .map(|v| {
            let noise = Vec3::new(rng.random(), rng.random(), rng.random()) - Vec3::splat(0.5);
            *v + noise * 0.0006
        })
        .collect();
    let triangles: Vec<[u32; 3]> = clean
        .triangles()
        .iter()
        .enumerate()
        .filter(|(i, _)| i % 50 != 7)
        .map(|(_, t)| *t)
        .collect();
    Mesh::new("scan", vertices, triangles).unwrap()
}

#[test]
fn a_noisy_open_scan_still_gives_sound_jaw_grasps() {
    let mesh = scanned_bottle();
    let report = graspkit_geometry::validate(&mesh);
    assert!(!report.watertight, "the scan must be open");
    let (object, g) = setup(mesh, "robotiq-2f85");
    let report = run(&antipodal(), &object, &g, "pinch", 32, 2);
    assert!(report.grasps.len() >= 10, "{} grasps", report.grasps.len());
    for gr in &report.grasps {
        let links: BTreeSet<usize> = gr.contacts.iter().map(|c| c.link).collect();
        assert_eq!(links.len(), 2, "both pads touch");
        assert!(!in_collision(&g, &gr.X_OG, &gr.pregrasp_q, &object.query));
        assert!(gr.epsilon > 0.0);
        assert!(
            gr.contacts
                .iter()
                .all(|c| c.normal.is_finite() && (c.normal.length() - 1.0).abs() < 1e-9)
        );
    }
}

/// Regression: the time limit was checked only between batches and the grasps' volumes
/// were computed after the loop, so `--time-limit 10` returned after 12.6 s. A limit that
/// has already passed now starts no restart and returns nothing.
#[test]
fn a_spent_time_limit_starts_no_restart() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)), "robotiq-2f85");
    let ctx = context(&object, &g, "pinch");
    let spent = Budget {
        time_limit: Some(std::time::Duration::ZERO),
        ..budget(64)
    };
    let report = plan(
        &antipodal(),
        &ctx,
        &spent,
        7,
        &RelevanceOptions::default(),
        &|_| {},
    );
    assert_eq!(report.restarts, 0);
    assert_eq!(report.stop, StopReason::TimeLimit);
    assert!(report.grasps.is_empty());
    // Without a limit the same call finds grasps, each with its volume.
    let report = plan(
        &antipodal(),
        &ctx,
        &budget(16),
        7,
        &RelevanceOptions::default(),
        &|_| {},
    );
    assert!(!report.grasps.is_empty());
    assert!(
        report
            .grasps
            .iter()
            .all(|g| g.volume.is_some_and(|v| v > 0.0))
    );
}

/// Issue 21: `--grasps N` on an object with fewer distinct grasps than N used to stop at a
/// small fixed restart budget; now a run goes on until the grasp set is exhausted
/// ([`SATURATION_WINDOW`] restarts without a new distinct grasp), deterministically.
#[test]
fn asking_for_more_grasps_than_exist_ends_when_the_set_is_exhausted() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.05, 0.05, 0.05)), "robotiq-2f85");
    let ctx = context(&object, &g, "pinch");
    let greedy = Budget {
        restarts: 1_000_000,
        grasps: Some(1_000_000),
        ..budget(0)
    };
    // Coarse merging (5 cm, 90°): a handful of distinct grasps, found in the first
    // batches, so the run saturates soon after.
    let options = RelevanceOptions {
        distance: 0.05,
        angle: std::f64::consts::FRAC_PI_2,
        half_turn_symmetric: true,
    };
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| plan(&antipodal(), &ctx, &greedy, 11, &options, &|_| {}))
    };
    let report = on(2);
    assert_eq!(report.stop, StopReason::Saturated);
    assert!(report.restarts >= SATURATION_WINDOW && report.restarts < 1_000_000);
    assert!(!report.grasps.is_empty());
    assert_eq!(report.relevant, report.grasps.len());
    // The last window added nothing: the same run cut one window short has them all.
    let shorter = Budget {
        restarts: report.restarts - SATURATION_WINDOW,
        ..greedy
    };
    let cut = plan(&antipodal(), &ctx, &shorter, 11, &options, &|_| {});
    assert_eq!(cut.relevant, report.relevant);
    let again = on(1);
    assert_eq!(
        (again.restarts, again.grasps.len()),
        (report.restarts, report.grasps.len())
    );
}

/// An interrupt (Ctrl-C in Python) stops the run after the batch that is running: the
/// report says so and holds that batch's grasps, which are those of an uninterrupted run
/// of as many restarts.
#[test]
fn an_interrupt_stops_after_the_running_batch() {
    let (object, g) = setup(shapes::cuboid(Vec3::new(0.06, 0.05, 0.12)), "robotiq-2f85");
    let ctx = context(&object, &g, "pinch");
    let wanted = Budget {
        grasps: Some(100_000),
        ..budget(10 * driver::BATCH)
    };
    let progress_calls = std::sync::atomic::AtomicUsize::new(0);
    let report = plan_until(
        &antipodal(),
        &ctx,
        &wanted,
        7,
        &RelevanceOptions::default(),
        &|_| {
            progress_calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        },
        &|| progress_calls.load(std::sync::atomic::Ordering::SeqCst) >= 1,
    );
    assert_eq!(report.stop, StopReason::Interrupted);
    assert_eq!(report.restarts, driver::BATCH);
    let same = plan(
        &antipodal(),
        &ctx,
        &Budget {
            grasps: Some(100_000),
            ..budget(driver::BATCH)
        },
        7,
        &RelevanceOptions::default(),
        &|_| {},
    );
    assert!(!report.grasps.is_empty());
    let poses = |r: &PlanReport| r.grasps.iter().map(|g| g.X_OG).collect::<Vec<_>>();
    assert_eq!(poses(&report), poses(&same));
}
