//! `graspkit plan --config / --set / --print-config`: the launch file of issue 21.

mod common;
use common::*;

use graspkit_grasp_file::GraspFile;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    tmp_in("plan_config", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs `graspkit plan ARGS` and returns its standard output; fails the test on error.
fn plan(args: &[&str]) -> String {
    let mut all = vec!["plan", "--quiet"];
    all.extend_from_slice(args);
    let out = graspkit(&all);
    assert!(out.status.success(), "plan {args:?}: {}", stderr(&out));
    String::from_utf8(out.stdout).unwrap()
}

/// The run's flags printed as a configuration, fed back, must write the same bytes.
fn assert_round_trip(name: &str, flags: &[&str]) {
    let (a, b, cfg) = (
        tmp(&format!("{name}_a.yaml")),
        tmp(&format!("{name}_b.yaml")),
        tmp(&format!("{name}_effective.yaml")),
    );
    let mut first = flags.to_vec();
    first.extend_from_slice(&["-o", s(&a)]);
    plan(&first);
    first.push("--print-config");
    let effective = plan(&first);
    std::fs::write(&cfg, &effective).unwrap();
    plan(&["--config", s(&cfg), "-o", s(&b)]);
    let (a, b) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(!a.is_empty() && a == b, "{name}: the grasp files differ");
    // Printing the printed configuration again changes nothing.
    assert_eq!(plan(&["--config", s(&cfg), "--print-config"]), effective);
}

#[test]
fn print_config_fed_back_gives_a_byte_identical_grasp_file() {
    let object = make_box(tmp("box.stl"), "0.05,0.06,0.1");
    let o = s(&object);
    let jaw = [
        "--object",
        o,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        "12",
        "--restarts",
        "32",
        "--seed",
        "5",
        "--mu",
        "0.6",
        "--merge-angle",
        "15",
    ];
    assert_round_trip("antipodal", &jaw);
    let sa = [
        "--object",
        o,
        "--gripper",
        "barrett",
        "--planner",
        "sa",
        "--restarts",
        "4",
        "--steps",
        "300",
        "--set",
        "planner.annealing.t0=1e5",
        "--set",
        "planner.annealing.best_list=5",
        "--edges",
        "6",
    ];
    assert_round_trip("sa", &sa);
}

#[test]
fn flags_override_set_and_set_overrides_the_file() {
    let object = make_box(tmp("box_override.stl"), "0.05,0.06,0.1");
    let cfg = tmp("override.yaml");
    let text = format!(
        "object: {{mesh: {}}}\ngripper: {{name: robotiq-2f85}}\nbudget: {{grasps: 5, max_restarts: 32}}\n",
        s(&object)
    );
    std::fs::write(&cfg, text).unwrap();
    let count = |extra: &[&str]| {
        let out = tmp("override_out.yaml");
        let mut args = vec!["--config", s(&cfg), "-o", s(&out)];
        args.extend_from_slice(extra);
        plan(&args);
        GraspFile::read(&out).unwrap().grasps.len()
    };
    assert_eq!(count(&[]), 5);
    assert_eq!(count(&["--set", "budget.grasps=6"]), 6);
    assert_eq!(count(&["--set", "budget.grasps=6", "--grasps", "7"]), 7);
}

#[test]
fn relative_paths_are_relative_to_the_launch_file() {
    let dir = tmp("relative");
    std::fs::create_dir_all(dir.join("runs")).unwrap();
    make_box(dir.join("box.stl"), "0.05,0.06,0.1");
    std::fs::write(
        dir.join("runs/plan.yaml"),
        "object: {mesh: ../box.stl}\ngripper: {name: robotiq-2f85}\nbudget: {grasps: 3, max_restarts: 16}\noutput: {file: out.json}\n",
    )
    .unwrap();
    plan(&["--config", s(&dir.join("runs/plan.yaml"))]);
    let written = GraspFile::read(&dir.join("runs/out.json")).unwrap();
    assert_eq!(written.grasps.len(), 3);
    assert!(
        written.object.mesh.ends_with("runs/../box.stl"),
        "{}",
        written.object.mesh
    );
}

#[test]
fn min_epsilon_keeps_only_grasps_at_least_that_good() {
    let object = make_box(tmp("box_eps.stl"), "0.05,0.06,0.1");
    let base = [
        "--object",
        s(&object),
        "--gripper",
        "robotiq-2f85",
        "--restarts",
        "16",
    ];
    let run = |out: &Path, extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend_from_slice(&["--grasps", "1000", "-o", s(out)]);
        args.extend_from_slice(extra);
        plan(&args);
        GraspFile::read(out).unwrap().grasps
    };
    let all = run(&tmp("eps_all.yaml"), &[]);
    let median = all[all.len() / 2].quality.epsilon;
    let some = run(
        &tmp("eps_some.yaml"),
        &["--min-epsilon", &format!("{median}")],
    );
    assert!(
        !some.is_empty() && some.len() < all.len(),
        "{} of {}",
        some.len(),
        all.len()
    );
    assert!(some.iter().all(|g| g.quality.epsilon >= median));
}

/// Dotted keys of a YAML mapping, sections included.
fn keys(v: &serde_json::Value, path: &str, out: &mut BTreeSet<String>) {
    if let serde_json::Value::Object(m) = v {
        for (k, sub) in m {
            let here = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            out.insert(here.clone());
            keys(sub, &here, out);
        }
    }
}

#[test]
fn the_example_launch_file_names_every_setting_and_runs() {
    let example = examples().join("plan.yaml");
    let printed = plan(&["--config", s(&example), "--print-config"]);
    let (mut named, mut all) = (BTreeSet::new(), BTreeSet::new());
    let text = std::fs::read_to_string(&example).unwrap();
    keys(&serde_saphyr::from_str(&text).unwrap(), "", &mut named);
    keys(&serde_saphyr::from_str(&printed).unwrap(), "", &mut all);
    // The example names the optional sidecar too; `validate` is null in both.
    named.remove("gripper.sidecar");
    assert_eq!(named, all);
    let out = tmp("example_grasps.yaml");
    plan(&[
        "--config",
        s(&example),
        "--restarts",
        "2",
        "--steps",
        "300",
        "--grasps",
        "3",
        "-o",
        s(&out),
    ]);
    assert!(
        GraspFile::read(&out)
            .unwrap()
            .object
            .mesh
            .ends_with("parts/l-bracket.stl")
    );
}

#[test]
fn the_shipped_part_meshes_are_what_mesh_make_writes() {
    for part in [
        "l-bracket",
        "z-bracket",
        "u-bracket",
        "holed-plate",
        "multi-side-bracket",
        "flanged-cylinder",
    ] {
        let made = make_mesh(tmp(&format!("{part}.stl")), part, &[]);
        let shipped = examples().join(format!("parts/{part}.stl"));
        assert_eq!(
            std::fs::read(made).unwrap(),
            std::fs::read(shipped).unwrap(),
            "{part}"
        );
    }
}
