//! Helpers shared by the CLI's end-to-end tests.
#![allow(dead_code)] // each test binary uses its own subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `graspkit` binary under test (its caches in a temporary folder, not the
/// user's home).
pub fn graspkit(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_graspkit"))
        .args(args)
        .env(
            "XDG_CACHE_HOME",
            std::env::temp_dir().join("graspkit-test-cache"),
        )
        .output()
        .expect("run graspkit")
}

/// A path in this test process's own temporary folder (`suite` keeps the suites apart).
pub fn tmp_in(suite: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("graspkit-{suite}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `graspkit mesh make box --size SIZE -o PATH`, asserting it worked; returns PATH.
pub fn make_box(path: PathBuf, size: &str) -> PathBuf {
    let out = graspkit(&[
        "mesh",
        "make",
        "box",
        "--size",
        size,
        "-o",
        path.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    path
}

/// `graspkit mesh make KIND ARGS... -o PATH`, asserting it worked; returns PATH.
pub fn make_mesh(path: PathBuf, kind: &str, args: &[&str]) -> PathBuf {
    let mut all = vec!["mesh", "make", kind];
    all.extend_from_slice(args);
    all.extend_from_slice(&["-o", path.to_str().unwrap()]);
    let out = graspkit(&all);
    assert!(out.status.success(), "{}", stderr(&out));
    path
}

pub fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

pub fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// A user error: exit code 2, a message naming `what`, and no panic.
pub fn assert_user_error(out: &Output, what: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert!(stderr.contains(what), "expected '{what}' in: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// In `dir`: `box.stl` (50 × 60 × 100 mm), `box.yaml` (4 Robotiq grasps of it, seed 0)
/// and `good.db` holding them, each made by the CLI, asserting it worked.
pub fn box_grasps_and_db(dir: &Path) {
    let s = |name: &str| dir.join(name).to_str().unwrap().to_string();
    make_box(dir.join("box.stl"), "0.05,0.06,0.1");
    let out = graspkit(&[
        "plan",
        "--object",
        &s("box.stl"),
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        "4",
        "--restarts",
        "16",
        "--quiet",
        "--out",
        &s("box.yaml"),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let out = graspkit(&["db", "import", &s("box.yaml"), "--db", &s("good.db")]);
    assert!(out.status.success(), "{}", stderr(&out));
}
