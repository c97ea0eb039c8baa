//! The plan request as a launch file: YAML round trips, unknown keys, `--set` semantics.

use graspkit::plan::{PlanRequest, ValidateOptions};
use graspkit::{ErrorKind, GripperRef, PlannerName};
use proptest::prelude::*;
use std::path::PathBuf;

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

/// Writes `text` as a launch file and loads it.
fn load(text: &str) -> graspkit::Result<PlanRequest> {
    let d = dir();
    let path = d.path().join("plan.yaml");
    std::fs::write(&path, text).unwrap();
    PlanRequest::load(&path)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Whatever the values, the YAML a request prints loads back to the same request and
    /// prints the same text again.
    #[test]
    fn a_printed_request_loads_back_to_itself(
        mu in 0.0..2.0f64,
        edges in 3usize..64,
        grasps in 1usize..100_000,
        seed in any::<u64>(),
        t0 in 1e-3..1e9f64,
        error_adjust in 1e-12..1.0f64,
        angle in 0.0..180.0f64,
        min_epsilon in 0.0..1.0f64,
        time_limit in proptest::option::of(1e-3..1e5f64),
        validate in proptest::option::of((1.0..200.0f64, 0.0..2.0f64)),
        planner in proptest::sample::select(PlannerName::ALL.to_vec()),
    ) {
        let mut r = PlanRequest::new("/objects/part.stl", GripperRef::named("barrett"));
        r.planner.name = Some(planner);
        r.planner.seed = seed;
        r.planner.annealing.schedule.t0 = t0;
        r.planner.annealing.schedule.error_adjust = error_adjust;
        r.quality.mu = mu;
        r.quality.edges = edges;
        r.quality.min_epsilon = min_epsilon;
        r.budget.grasps = grasps;
        r.budget.time_limit = time_limit;
        r.relevance.angle_degrees = angle;
        r.validate = validate.map(|(force, mu)| ValidateOptions { force, mu });
        let text = r.to_yaml();
        let back = load(&text).unwrap();
        prop_assert_eq!(&back, &r);
        prop_assert_eq!(back.to_yaml(), text);
    }
}

#[test]
fn unknown_keys_are_refused_with_their_dotted_path() {
    let e = load("budget: {grasps: 3, restarts: 9}\n").unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadInput);
    let m = e.to_string();
    assert!(
        m.contains("plan.yaml: unknown key `budget.restarts`"),
        "{m}"
    );
    assert!(
        m.contains("max_restarts"),
        "the message lists the keys there: {m}"
    );
    let m = load("planer: {name: sa}\n").unwrap_err().to_string();
    assert!(
        m.contains("unknown key `planer` (keys of the top level:"),
        "{m}"
    );
    let m = load("validate: {force: 30, squeeze: 2}\n")
        .unwrap_err()
        .to_string();
    assert!(m.contains("`validate.squeeze`"), "{m}");
    // A value of the wrong type is reported where it is, by the YAML reader.
    let m = load("quality: {mu: high}\n").unwrap_err().to_string();
    assert!(m.contains("line 1") && m.contains("mu"), "{m}");
    // A value out of range is named by its key and the file.
    let m = load("planner: {normal: {rolls: 0}}\n")
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("plan.yaml: planner.normal.rolls must be between 1"),
        "{m}"
    );
}

#[test]
fn an_empty_file_is_the_defaults_and_partial_sections_keep_theirs() {
    assert_eq!(load("").unwrap(), PlanRequest::default());
    let r = load("planner: {annealing: {t0: 5.0}}\n").unwrap();
    assert_eq!(r.planner.annealing.schedule.t0, 5.0);
    assert_eq!(
        r.planner.annealing.steps,
        PlanRequest::default().planner.annealing.steps
    );
    assert_eq!(r.budget, PlanRequest::default().budget);
}

#[test]
fn relative_paths_follow_the_file_and_absolute_ones_stay() {
    let d = dir();
    let sub = d.path().join("cfg");
    std::fs::create_dir_all(&sub).unwrap();
    let path = sub.join("plan.yaml");
    std::fs::write(
        &path,
        "object: {mesh: ../m.stl}\ngripper: {name: hands/h.urdf}\noutput: {file: /abs/g.yaml, db: g.db}\n",
    )
    .unwrap();
    let r = PlanRequest::load(&path).unwrap();
    assert_eq!(r.object.mesh, sub.join("../m.stl"));
    assert_eq!(PathBuf::from(&r.gripper.name), sub.join("hands/h.urdf"));
    assert_eq!(r.output.file, Some(PathBuf::from("/abs/g.yaml")));
    assert_eq!(r.output.db, Some(sub.join("g.db")));
    // A built-in gripper's name is a name, not a path.
    std::fs::write(&path, "gripper: {name: robotiq-2f85}\n").unwrap();
    assert_eq!(
        PlanRequest::load(&path).unwrap().gripper.name,
        "robotiq-2f85"
    );
    // Nor is a misspelt one: the error names what the user wrote.
    std::fs::write(&path, "gripper: {name: robotiq}\n").unwrap();
    assert_eq!(PlanRequest::load(&path).unwrap().gripper.name, "robotiq");
}

#[test]
fn set_changes_one_key_and_names_what_it_refuses() {
    let mut r = PlanRequest::default();
    r.set("planner.annealing.t0", "1e5").unwrap();
    assert_eq!(r.planner.annealing.schedule.t0, 1e5);
    r.set("planner.name", "normal").unwrap();
    assert_eq!(r.planner.name, Some(PlannerName::Normal));
    // An absent section starts from its defaults.
    r.set("validate.force", "25").unwrap();
    assert_eq!(
        r.validate,
        Some(ValidateOptions {
            force: 25.0,
            ..ValidateOptions::default()
        })
    );
    r.set("validate", "null").unwrap();
    assert_eq!(r.validate, None);
    let before = r.clone();
    for (key, value, says) in [
        (
            "planner.anneal.t0",
            "1",
            "unknown key `planner.anneal` (keys of planner:",
        ),
        ("budget.grasps.most", "1", "budget.grasps has no keys"),
        ("budget.grasps", "many", "invalid type"),
        ("quality.mu", "-1", "mu must be a finite number >= 0"),
        (
            "planner.annealing.steps",
            "0",
            "planner.annealing.steps must be between 1",
        ),
    ] {
        let e = r.set(key, value).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::BadInput);
        assert!(e.to_string().contains(&format!("--set {key}")), "{e}");
        assert!(e.to_string().contains(says), "{key}: {e}");
        assert_eq!(r, before, "a refused --set changes nothing");
    }
}

#[test]
fn effective_names_the_planner_its_cap_and_the_symmetry() {
    let r = PlanRequest::new("box.stl", GripperRef::named("robotiq-2f85"));
    let (e, _) = r.effective().unwrap();
    assert_eq!(e.planner.name, Some(PlannerName::Antipodal));
    assert_eq!(
        e.budget.max_restarts,
        Some(PlannerName::Antipodal.default_restarts())
    );
    assert_eq!(e.relevance.half_turn_symmetric, Some(true));
    let (e, _) = PlanRequest::new("box.stl", GripperRef::named("barrett"))
        .effective()
        .unwrap();
    assert_eq!(e.planner.name, Some(PlannerName::Sa));
    assert_eq!(e.relevance.half_turn_symmetric, Some(false));
    let mut bad = PlanRequest::new("box.stl", GripperRef::named("barrett"));
    bad.planner.name = Some(PlannerName::Antipodal);
    assert!(
        bad.effective()
            .err()
            .unwrap()
            .to_string()
            .contains("needs a parallel jaw")
    );
    let none = PlanRequest::default().effective().err().unwrap();
    assert!(none.to_string().contains("no object"), "{none}");
}
