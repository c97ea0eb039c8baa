//! End-to-end runs of the `graspkit` binary: outputs, exit codes and error messages.

mod common;
use common::*;

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    tmp_in("cli", name)
}

#[test]
fn make_then_info_reports_the_bottle() {
    let path = tmp("bottle.stl");
    let out = graspkit(&["mesh", "make", "bottle", "-o", path.to_str().unwrap()]);
    assert!(out.status.success());
    let info = json(&graspkit(&[
        "mesh",
        "info",
        path.to_str().unwrap(),
        "--json",
    ]));
    for key in [
        "triangles",
        "vertices",
        "watertight",
        "bbox_min",
        "bbox_max",
        "volume",
        "center_of_mass",
        "rho",
        "inertia",
        "mass_properties_from",
        "warnings",
    ] {
        assert!(info.get(key).is_some(), "missing {key}");
    }
    assert_eq!(info["watertight"], true);
    assert_eq!(info["mass_properties_from"], "mesh");
    assert_eq!(info["bbox_min"]["z"], 0.0);
    let v = info["volume"].as_f64().unwrap();
    // Body cylinder alone is π·0.035²·0.15 = 5.77e-4 m³; with shoulder and neck a bit more.
    assert!(v > 5.7e-4 && v < 7.5e-4, "{v}");
    assert!(info["warnings"].as_array().unwrap().is_empty());
}

#[test]
fn scale_flag_converts_a_millimetre_box() {
    let path = tmp("box_mm.obj");
    make_box(path.clone(), "50,80,120");
    let raw = json(&graspkit(&[
        "mesh",
        "info",
        path.to_str().unwrap(),
        "--json",
    ]));
    assert!(
        raw["units_hint"]
            .as_str()
            .unwrap()
            .contains("--scale 0.001")
    );
    let scaled = json(&graspkit(&[
        "mesh",
        "info",
        path.to_str().unwrap(),
        "--scale",
        "0.001",
        "--json",
    ]));
    assert!(scaled["units_hint"].is_null());
    assert!((scaled["volume"].as_f64().unwrap() - 0.05 * 0.08 * 0.12).abs() < 1e-12);
}

#[test]
fn quality_of_the_tetrahedron_grasp() {
    let file = examples().join("tetrahedron_grasp.json");
    let q = json(&graspkit(&["quality", file.to_str().unwrap(), "--json"]));
    assert_eq!(q["force_closure"], true);
    assert!((q["epsilon"].as_f64().unwrap() - 0.343027).abs() < 5e-7);
    assert_eq!(q["wrenches"], 32);
    assert_eq!(q["rank"], 6);
    // Flags override the file: no friction, no force closure.
    let q0 = json(&graspkit(&[
        "quality",
        file.to_str().unwrap(),
        "--mu",
        "0",
        "--json",
    ]));
    assert_eq!(q0["force_closure"], false);
    assert_eq!(q0["epsilon"], 0.0);
}

#[test]
fn parallel_jaw_pinch_is_rank_five() {
    let q = json(&graspkit(&[
        "quality",
        examples().join("parallel_jaw_grasp.json").to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(q["rank"], 5);
    assert_eq!(q["force_closure"], false);
}

#[test]
fn bad_contacts_files_exit_2_with_the_place() {
    let cases = [
        (
            "{\"center_of_mass\": {\"x\": 0, \"y\": 0}, \"torque_scale\": 1, \"contacts\": []}",
            "missing field `z`",
        ),
        (
            "{\"center_of_mass\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"torque_scale\": -1, \"contacts\": []}",
            "torque_scale",
        ),
        (
            "{\"center_of_mass\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"torque_scale\": 1, \"contacts\": [{\"point\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"normal\": {\"x\": 0, \"y\": 0, \"z\": 0}}]}",
            "contacts[0].normal",
        ),
        (
            "{\"center_of_mass\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"torque_scale\": 1, \"edges\": 2, \"contacts\": []}",
            "edges",
        ),
        (
            "{\"center_of_mass\": {\"x\": 0, \"y\": 0, \"z\": 0}, \"torque_scale\": 1, \"contacts\": [], \"extra\": 1}",
            "unknown field `extra`",
        ),
        ("[1, 2", "line 1"),
        ("", "EOF"),
    ];
    for (i, (text, what)) in cases.iter().enumerate() {
        let path = tmp(&format!("bad{i}.json"));
        std::fs::write(&path, text).unwrap();
        let out = graspkit(&["quality", path.to_str().unwrap()]);
        assert_user_error(&out, what);
        assert_user_error(&out, path.to_str().unwrap());
    }
}

#[test]
fn bad_mesh_files_exit_2_naming_the_file() {
    let cases: [(&str, Vec<u8>, &str); 5] = [
        ("empty.stl", vec![], "empty"),
        ("short.stl", vec![0; 60], "at least 84"),
        (
            "liar.stl",
            {
                let mut b = vec![0u8; 84];
                b[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
                b
            },
            "4294967295",
        ),
        (
            "garbage.ply",
            b"ply\nthis is not a header\n".to_vec(),
            "PLY",
        ),
        ("noformat.xyz", b"hello".to_vec(), "unknown mesh format"),
    ];
    for (name, bytes, what) in cases {
        let path = tmp(name);
        std::fs::write(&path, bytes).unwrap();
        let out = graspkit(&["mesh", "info", path.to_str().unwrap()]);
        assert_user_error(&out, what);
        assert_user_error(&out, name);
    }
    assert_user_error(
        &graspkit(&["mesh", "info", "/no/such/file.stl"]),
        "/no/such/file.stl",
    );
}

#[test]
fn bad_flags_exit_2() {
    let out = tmp("x.stl");
    let o = out.to_str().unwrap();
    assert_user_error(
        &graspkit(&["mesh", "make", "sphere", "--radius=-1", "-o", o]),
        "--radius",
    );
    assert_user_error(
        &graspkit(&["mesh", "make", "cylinder", "--segments", "2", "-o", o]),
        "--segments",
    );
    assert_user_error(
        &graspkit(&["mesh", "make", "box", "-o", tmp("x.dae").to_str().unwrap()]),
        ".stl or .obj",
    );
    assert_user_error(&graspkit(&["mesh", "make", "teapot", "-o", o]), "teapot");
    assert_user_error(
        &graspkit(&["mesh", "info", "x.stl", "--scale", "0"]),
        "--scale",
    );
    assert_eq!(graspkit(&["frobnicate"]).status.code(), Some(2));
}

#[test]
fn help_lists_subcommands_with_examples() {
    let top = String::from_utf8(graspkit(&["--help"]).stdout).unwrap();
    assert!(top.contains("mesh") && top.contains("quality") && top.contains("Examples"));
    for sub in [
        &["mesh", "info", "--help"][..],
        &["mesh", "make", "--help"],
        &["quality", "--help"],
    ] {
        let h = String::from_utf8(graspkit(sub).stdout).unwrap();
        assert!(h.contains("Examples:"), "{sub:?}");
    }
}

#[test]
fn box_size_needs_three_values() {
    assert_user_error(
        &graspkit(&[
            "mesh",
            "make",
            "box",
            "--size",
            "0.1,0.2",
            "-o",
            tmp("y.stl").to_str().unwrap(),
        ]),
        "three lengths",
    );
}

/// Regression: `graspkit mesh info … | head` used to panic with "failed printing to stdout".
#[test]
fn closed_stdout_pipe_is_not_a_panic() {
    let path = tmp("pipe_sphere.stl");
    assert!(
        graspkit(&[
            "mesh",
            "make",
            "sphere",
            "--segments",
            "400",
            "--rings",
            "200",
            "-o",
            path.to_str().unwrap()
        ])
        .status
        .success()
    );
    for args in [
        &["mesh", "info", path.to_str().unwrap()][..],
        &["mesh", "info", path.to_str().unwrap(), "--json"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_graspkit"))
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take()); // the reader goes away before any output is written
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(out.status.success(), "{stderr}");
    }
}

#[test]
fn human_readable_reports_go_to_stdout() {
    let path = tmp("table_box.stl");
    assert!(
        graspkit(&["mesh", "make", "box", "-o", path.to_str().unwrap()])
            .status
            .success()
    );
    let out = graspkit(&["mesh", "info", path.to_str().unwrap()]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("watertight           yes") && text.contains("rho"),
        "{text}"
    );
    let q = graspkit(&[
        "quality",
        examples().join("tetrahedron_grasp.json").to_str().unwrap(),
    ]);
    let text = String::from_utf8(q.stdout).unwrap();
    assert!(text.contains("epsilon (L1)    0.343027"), "{text}");
}
