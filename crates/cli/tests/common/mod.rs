//! Helpers shared by the CLI's end-to-end tests.
#![allow(dead_code)] // each test binary uses its own subset

use std::path::PathBuf;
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
