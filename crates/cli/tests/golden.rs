//! Golden files: the same seed gives byte-identical grasp files, design tables and lift
//! verdicts, before and after a refactor. The files in `tests/golden/` were written by the
//! binary before the application layer existed (architecture issue); a change that alters
//! any of them changes behaviour and must say why.
//!
//! To write them anew (only for a deliberate change of behaviour):
//! `GRASPKIT_BLESS=1 cargo nextest run -p graspkit-cli --test golden`.

mod common;
use common::*;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

/// A fresh working folder per test, so that the paths recorded in files are relative and
/// the same on every machine.
fn workdir(test: &str) -> PathBuf {
    let dir = tmp_in("golden", test);
    let _ = std::fs::remove_file(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `graspkit` with the words of `args` in `dir`, asserting success.
fn run_in(dir: &Path, args: &str) -> Output {
    let args: Vec<&str> = args.split_whitespace().collect();
    let out = Command::new(env!("CARGO_BIN_EXE_graspkit"))
        .args(&args)
        .current_dir(dir)
        .env(
            "XDG_CACHE_HOME",
            std::env::temp_dir().join("graspkit-test-cache"),
        )
        .output()
        .expect("run graspkit");
    assert!(out.status.success(), "graspkit {args:?}: {}", stderr(&out));
    out
}

/// Compares `actual` with the golden file `name`, or writes it when blessing.
fn check_golden(name: &str, actual: &[u8]) {
    let path = golden_dir().join(name);
    if std::env::var_os("GRASPKIT_BLESS").is_some() {
        std::fs::create_dir_all(golden_dir()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with GRASPKIT_BLESS=1)", path.display()));
    if expected != actual {
        let a = String::from_utf8_lossy(actual);
        let e = String::from_utf8_lossy(&expected);
        let line = a
            .lines()
            .zip(e.lines())
            .position(|(x, y)| x != y)
            .unwrap_or(a.lines().count().min(e.lines().count()));
        panic!(
            "{name} differs from its golden file at line {}:\n  golden: {}\n  now:    {}",
            line + 1,
            e.lines().nth(line).unwrap_or("<end>"),
            a.lines().nth(line).unwrap_or("<end>")
        );
    }
}

/// Removes wall-clock fields (they differ between runs) from a JSON report, recursively.
fn without_timings(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            for k in ["seconds", "wall_seconds", "micros"] {
                m.remove(k);
            }
            m.values_mut().for_each(without_timings);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(without_timings),
        _ => {}
    }
}

fn json_golden(name: &str, stdout: &[u8]) {
    let mut v: serde_json::Value = serde_json::from_slice(stdout).expect("JSON on stdout");
    without_timings(&mut v);
    let mut text = serde_json::to_string_pretty(&v).unwrap();
    text.push('\n');
    check_golden(name, text.as_bytes());
}

#[test]
fn antipodal_plan_of_a_bottle_is_byte_identical() {
    let dir = workdir("antipodal");
    run_in(&dir, "mesh make bottle -o bottle.stl");
    run_in(
        &dir,
        "plan --object bottle.stl --gripper robotiq-2f85 --grasps 25 --restarts 32 --seed 7 --threads 2 --quiet --out bottle.yaml",
    );
    check_golden(
        "plan_antipodal_bottle.yaml",
        &std::fs::read(dir.join("bottle.yaml")).unwrap(),
    );
}

#[test]
fn annealing_plan_of_a_ball_with_the_barrett_is_byte_identical() {
    let dir = workdir("sa");
    run_in(
        &dir,
        "mesh make sphere --radius 0.035 --segments 32 --rings 16 -o ball.stl",
    );
    run_in(
        &dir,
        "plan --object ball.stl --gripper barrett --planner sa --restarts 8 --steps 4000 --seed 3 --quiet --out ball.json",
    );
    check_golden(
        "plan_sa_ball_barrett.json",
        &std::fs::read(dir.join("ball.json")).unwrap(),
    );
}

#[test]
fn normal_constrained_plan_of_a_box_with_the_velvet_is_byte_identical() {
    let dir = workdir("normal");
    run_in(&dir, "mesh make box --size 0.04,0.05,0.08 -o box.stl");
    run_in(
        &dir,
        "plan --object box.stl --gripper velvet --restarts 16 --grasps 20 --seed 5 --keep-all --quiet --out box.yaml",
    );
    check_golden(
        "plan_normal_box_velvet.yaml",
        &std::fs::read(dir.join("box.yaml")).unwrap(),
    );
}

#[test]
fn design_table_for_a_ball_is_identical() {
    let dir = workdir("design");
    run_in(
        &dir,
        "mesh make sphere --radius 0.04 --segments 32 --rings 16 -o ball.stl",
    );
    let out = run_in(
        &dir,
        "design --object ball.stl --poses 20 --seed 2 --json --quiet --out designed",
    );
    json_golden("design_ball.json", &out.stdout);
    check_golden(
        "design_ball_grasps.yaml",
        &std::fs::read(dir.join("designed/grasps-ball.yaml")).unwrap(),
    );
}

#[test]
fn lift_verdicts_are_identical() {
    let dir = workdir("lift");
    run_in(&dir, "mesh make box --size 0.05,0.06,0.1 -o box.stl");
    run_in(
        &dir,
        "plan --object box.stl --gripper robotiq-2f85 --grasps 6 --restarts 16 --seed 4 --quiet --out box.yaml",
    );
    let out = run_in(
        &dir,
        "simulate lift --object box.stl --gripper robotiq-2f85 --grasps box.yaml --threads 2 --json",
    );
    json_golden("lift_box_robotiq.json", &out.stdout);
}

#[test]
fn validated_plan_is_byte_identical() {
    let dir = workdir("validate");
    run_in(
        &dir,
        "mesh make cylinder --radius 0.03 --height 0.1 --segments 32 -o can.stl",
    );
    run_in(
        &dir,
        "plan --object can.stl --gripper robotiq-2f85 --grasps 4 --restarts 16 --seed 9 --validate --quiet --out can.yaml",
    );
    check_golden(
        "plan_validated_can.yaml",
        &std::fs::read(dir.join("can.yaml")).unwrap(),
    );
}
