//! Grippers end to end: `gripper list|show|export`, URDF grippers, and `grasp eval`
//! (closing, approach, scene export, obstacles, bad pose files).

mod common;
use common::*;

use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    tmp_in("gripper", name)
}

/// `graspkit grasp eval --object OBJECT --gripper GRIPPER --pose POSE EXTRA...` as JSON.
fn eval_json(object: &str, gripper: &str, pose: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec![
        "grasp",
        "eval",
        "--object",
        object,
        "--gripper",
        gripper,
        "--pose",
        pose,
    ];
    args.extend_from_slice(extra);
    json(&graspkit(&args))
}

#[test]
fn grasp_eval_closes_the_parallel_jaw_on_a_box() {
    let object = tmp("grasp_box.stl");
    make_box(object.clone(), "0.06,0.05,0.12");
    let pose = examples().join("box_top_grasp_pose.json");
    let out = eval_json(
        object.to_str().unwrap(),
        "robotiq-2f85",
        pose.to_str().unwrap(),
        &["--close", "--json"],
    );
    let opening = out["joints"]["left_finger_joint"].as_f64().unwrap()
        + out["joints"]["right_finger_joint"].as_f64().unwrap();
    assert!((opening - 0.05).abs() < 5e-4, "{opening}");
    assert_eq!(out["quality"]["force_closure"], true);
    assert!(out["collision"].as_array().unwrap().is_empty());
    let contacts = out["contacts"].as_array().unwrap();
    assert!(contacts.len() >= 4);
    for c in contacts {
        assert!((c["point"]["y"].as_f64().unwrap().abs() - 0.025).abs() < 1e-6);
        assert!(c["link"].as_str().unwrap().ends_with("finger"));
    }
    // Without --close the fully open jaw touches nothing.
    let open = eval_json(
        object.to_str().unwrap(),
        "robotiq-2f85",
        pose.to_str().unwrap(),
        &["--json"],
    );
    assert!(open["contacts"].as_array().unwrap().is_empty());
    assert_eq!(open["quality"]["epsilon"], 0.0);
}

#[test]
fn gripper_list_and_show() {
    let list = json(&graspkit(&["gripper", "list", "--json"]));
    assert!(
        list.as_array()
            .unwrap()
            .iter()
            .any(|g| g["name"] == "robotiq-2f85")
    );
    let show = json(&graspkit(&["gripper", "show", "robotiq-2f85", "--json"]));
    assert_eq!(show["joints"][1]["mimic"]["joint"], "left_finger_joint");
    assert!((show["X_EG"]["position"]["z"].as_f64().unwrap() - 0.15).abs() < 1e-12);
    assert_user_error(
        &graspkit(&["gripper", "show", "teapot-hand"]),
        "unknown gripper 'teapot-hand'",
    );
}

#[test]
fn bad_pose_files_exit_2_naming_the_field() {
    let object = tmp("pose_box.stl");
    assert!(
        graspkit(&["mesh", "make", "box", "-o", object.to_str().unwrap()])
            .status
            .success()
    );
    let cases = [
        (
            r#"{"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 2}}"#,
            "norm is 2",
        ),
        (
            r#"{"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}, "joints": {"elbow": 1}}"#,
            "joints.elbow",
        ),
        (
            r#"{"position": {"x": 0, "y": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#,
            "missing field `z`",
        ),
    ];
    for (i, (text, what)) in cases.iter().enumerate() {
        let pose = tmp(&format!("pose{i}.json"));
        std::fs::write(&pose, text).unwrap();
        let out = graspkit(&[
            "grasp",
            "eval",
            "--object",
            object.to_str().unwrap(),
            "--gripper",
            "robotiq-2f85",
            "--pose",
            pose.to_str().unwrap(),
        ]);
        assert_user_error(&out, what);
        assert_user_error(&out, pose.to_str().unwrap());
    }
}

#[test]
fn urdf_grippers_load_from_files_and_report_sidecar_errors() {
    let dir = tmp("urdf_gripper");
    std::fs::create_dir_all(&dir).unwrap();
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../gripper/assets/franka_panda_hand");
    for f in [
        "panda_hand.urdf",
        "panda_hand.yaml",
        "hand.obj",
        "finger.obj",
    ] {
        std::fs::copy(assets.join(f), dir.join(f)).unwrap();
    }
    let urdf = dir.join("panda_hand.urdf");
    let show = json(&graspkit(&[
        "gripper",
        "show",
        urdf.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(show["name"], "panda-hand");
    let bad = dir.join("bad.yaml");
    std::fs::write(
        &bad,
        std::fs::read_to_string(dir.join("panda_hand.yaml"))
            .unwrap()
            .replace("link: panda_leftfinger", "link: panda_thumb"),
    )
    .unwrap();
    let out = graspkit(&[
        "gripper",
        "show",
        urdf.to_str().unwrap(),
        "--sidecar",
        bad.to_str().unwrap(),
    ]);
    assert_user_error(&out, "no link 'panda_thumb'");
    assert_user_error(&out, "bad.yaml");
    std::fs::remove_file(dir.join("finger.obj")).unwrap();
    assert_user_error(
        &graspkit(&["gripper", "show", urdf.to_str().unwrap()]),
        "finger.obj: mesh not found",
    );
}

#[test]
fn approach_close_and_export_a_scene() {
    let object = tmp("approach_ball.stl");
    assert!(
        graspkit(&[
            "mesh",
            "make",
            "sphere",
            "--radius",
            "0.035",
            "-o",
            object.to_str().unwrap()
        ])
        .status
        .success()
    );
    let pose = tmp("above.json");
    std::fs::write(&pose, r#"{"position": {"x": 0, "y": 0, "z": 0.2}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}"#).unwrap();
    let scene = tmp("scene.obj");
    let out = eval_json(
        object.to_str().unwrap(),
        "barrett",
        pose.to_str().unwrap(),
        &[
            "--approach",
            "--close",
            "--export",
            scene.to_str().unwrap(),
            "--json",
        ],
    );
    assert_eq!(out["quality"]["force_closure"], true);
    assert!((out["approach_distance"].as_f64().unwrap() - 0.2145).abs() < 1e-6);
    let text = std::fs::read_to_string(&scene).unwrap();
    for group in ["g object", "g palm", "g f1_distal", "g contacts"] {
        assert!(text.contains(group), "{group} missing");
    }
    // The exported scene is itself a loadable mesh file.
    assert!(
        graspkit(&["mesh", "info", scene.to_str().unwrap(), "--json"])
            .status
            .success()
    );
    // The same scene as binary glTF; an unknown extension is refused.
    for (name, code) in [("scene.glb", 0), ("scene.ply", 2)] {
        let path = tmp(name);
        let out = graspkit(&[
            "grasp",
            "eval",
            "--object",
            object.to_str().unwrap(),
            "--gripper",
            "barrett",
            "--pose",
            pose.to_str().unwrap(),
            "--export",
            path.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(code), "{name}");
        if code == 0 {
            assert_eq!(&std::fs::read(&path).unwrap()[..4], b"glTF");
        } else {
            assert!(String::from_utf8_lossy(&out.stderr).contains(".glb or .obj"));
            assert!(!path.exists());
        }
    }
}

#[test]
fn gripper_export_writes_a_loadable_urdf() {
    let dir = tmp("export_frog");
    let out = graspkit(&["gripper", "export", "frog", "-o", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let show = json(&graspkit(&[
        "gripper",
        "show",
        dir.join("frog.urdf").to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(show["name"], "frog");
    assert_eq!(show["links"].as_array().unwrap().len(), 16);
}

#[test]
fn obstacles_are_reported() {
    let object = tmp("obst_box.stl");
    make_box(object.clone(), "0.06,0.05,0.12");
    // A wide slab around the box, 90 mm thick: the open fingers reach into it.
    let slab = tmp("slab.stl");
    make_box(slab.clone(), "0.3,0.3,0.09");
    let pose = examples().join("box_top_grasp_pose.json");
    let out = eval_json(
        object.to_str().unwrap(),
        "robotiq-2f85",
        pose.to_str().unwrap(),
        &["--obstacle", slab.to_str().unwrap(), "--json"],
    );
    let hits: Vec<&str> = out["obstacle_collision"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert!(
        hits.contains(&"left_finger") && hits.contains(&"right_finger"),
        "{hits:?}"
    );
    assert_user_error(
        &graspkit(&[
            "grasp",
            "eval",
            "--object",
            object.to_str().unwrap(),
            "--gripper",
            "robotiq-2f85",
            "--pose",
            pose.to_str().unwrap(),
            "--obstacle",
            "/no/such.stl",
        ]),
        "/no/such.stl",
    );
}
