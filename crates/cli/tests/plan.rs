//! `graspkit plan` end to end: files, determinism, empty results and bad input.

mod common;
use common::*;

use graspkit_grasp_file::GraspFile;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    tmp_in("plan", name)
}

#[test]
fn plans_a_box_into_a_valid_sorted_grasp_file() {
    let object = make_box(tmp("plan_box.stl"), "0.06,0.05,0.12");
    let out_file = tmp("plan_box.json");
    let out = graspkit(&[
        "plan",
        "--object",
        object.to_str().unwrap(),
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        "10",
        "--seed",
        "3",
        "--out",
        out_file.to_str().unwrap(),
        "--json",
        "--quiet",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["planner"], "antipodal");
    assert_eq!(summary["written"], 10);
    assert!(summary["force_closure"].as_u64().unwrap() >= 10);
    let file = GraspFile::read(&out_file).unwrap();
    assert_eq!(file.gripper.name, "robotiq-2f85");
    assert_eq!(file.grasps.len(), 10);
    for (i, g) in file.grasps.iter().enumerate() {
        assert_eq!(g.id, i as u64);
        assert!(g.quality.force_closure && g.quality.volume > 0.0);
        let w = g.width.unwrap();
        assert!(
            (w - 0.05).abs() < 5e-4 || (w - 0.06).abs() < 5e-4,
            "width {w}"
        );
        assert_eq!(g.pregrasp_width, Some(0.085));
        assert_eq!(g.planner.name, "antipodal");
        assert_eq!(g.planner.seed, 3);
    }
    assert!(
        file.grasps
            .windows(2)
            .all(|w| w[0].quality.epsilon >= w[1].quality.epsilon)
    );
    assert!(stderr(&out).contains("distinct after the relevance filter"));
}

#[test]
fn the_same_seed_writes_the_same_bytes_on_one_or_two_threads() {
    let object = make_box(tmp("det_box.stl"), "0.05,0.07,0.1");
    let mut texts = Vec::new();
    for (planner, threads) in [
        ("antipodal", "1"),
        ("antipodal", "2"),
        ("sa", "1"),
        ("sa", "2"),
    ] {
        let path = tmp(&format!("det_{planner}_{threads}.yaml"));
        let out = graspkit(&[
            "plan",
            "--object",
            object.to_str().unwrap(),
            "--gripper",
            "robotiq-2f85",
            "--planner",
            planner,
            "--restarts",
            "16",
            "--steps",
            "500",
            "--seed",
            "11",
            "--threads",
            threads,
            "--grasps",
            "20",
            "--quiet",
            "--out",
            path.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        texts.push(std::fs::read(&path).unwrap());
    }
    assert!(!texts[0].is_empty());
    assert_eq!(
        texts[0], texts[1],
        "antipodal differs with the thread count"
    );
    assert_eq!(texts[2], texts[3], "sa differs with the thread count");
}

#[test]
fn an_object_wider_than_the_jaws_gives_an_empty_file_and_a_reason() {
    let object = make_box(tmp("big_box.stl"), "0.3,0.3,0.3");
    let out_file = tmp("big_box.yaml");
    let out = graspkit(&[
        "plan",
        "--object",
        object.to_str().unwrap(),
        "--gripper",
        "robotiq-2f85",
        "--quiet",
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).contains("no grasp found: the object's smallest extent (0.300 m) is wider than the jaws open (0.085 m)"), "{}", stderr(&out));
    assert!(GraspFile::read(&out_file).unwrap().grasps.is_empty());
}

#[test]
fn a_mesh_in_millimetres_is_warned_about_and_scale_fixes_it() {
    let object = make_box(tmp("mm_box.stl"), "60,50,120");
    let out = graspkit(&[
        "plan",
        "--object",
        object.to_str().unwrap(),
        "--gripper",
        "robotiq-2f85",
        "--quiet",
        "--grasps",
        "5",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        stderr(&out).contains("scale it by 0.001"),
        "{}",
        stderr(&out)
    );
    let out = graspkit(&[
        "plan",
        "--object",
        object.to_str().unwrap(),
        "--gripper",
        "robotiq-2f85",
        "--quiet",
        "--grasps",
        "5",
        "--scale",
        "0.001",
        "--format",
        "json",
    ]);
    assert!(out.status.success());
    assert!(!stderr(&out).contains("scale it by"));
    let file = GraspFile::parse("stdout", &String::from_utf8_lossy(&out.stdout)).unwrap();
    assert_eq!(file.grasps.len(), 5);
    assert_eq!(file.object.scale, 0.001);
}

#[test]
fn bad_requests_exit_2_with_the_reason() {
    let object = make_box(tmp("bad_box.stl"), "0.05,0.05,0.05");
    let o = object.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--gripper", "barrett", "--planner", "antipodal"],
            "needs a parallel jaw",
        ),
        (
            vec!["--gripper", "velvet", "--contacts", "thumb"],
            "no contact set 'thumb'",
        ),
        (
            vec!["--gripper", "robotiq-2f85", "--threads", "0"],
            "--threads",
        ),
        (vec!["--gripper", "robotiq-2f85", "--mu=-1"], "--mu"),
        (
            vec!["--gripper", "robotiq-2f85", "--time-limit", "0"],
            "--time-limit",
        ),
        (vec!["--gripper", "robotiq-2f85", "--json"], "needs --out"),
        (
            vec!["--gripper", "hand-of-god"],
            "unknown gripper 'hand-of-god'",
        ),
        (
            vec!["--gripper", "robotiq-2f85", "--merge-angle", "200"],
            "--merge-angle",
        ),
    ];
    for (extra, what) in cases {
        let mut args = vec!["plan", "--object", o, "--quiet"];
        args.extend(extra);
        let out = graspkit(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(what),
            "expected '{what}' in: {}",
            stderr(&out)
        );
    }
    let out = graspkit(&[
        "plan",
        "--object",
        "/nonexistent/x.stl",
        "--gripper",
        "robotiq-2f85",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("/nonexistent/x.stl"));
}
