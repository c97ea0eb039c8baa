//! `graspkit frog calibrate`, `frog grasp` and `frog pull` as a user runs them: a
//! calibration file, a soft grasp from it with its traces as CSV and the run as glTF, the
//! JSON report, and a hard pull's curve as CSV and SVG.

mod common;
use common::{graspkit, stderr, tmp_in};

fn tmp(name: &str) -> std::path::PathBuf {
    tmp_in("frog", name)
}

#[test]
fn calibrate_then_grasp_softly_writes_the_calibration_traces_and_recording() {
    let cal = tmp("cal.json");
    let out = graspkit(&[
        "frog",
        "calibrate",
        "--trials",
        "2",
        "-o",
        cal.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("f_nc(p) of frog from 2 contact-free closes"),
        "{text}"
    );
    let ball = tmp("ball.stl");
    let made = graspkit(&[
        "mesh",
        "make",
        "sphere",
        "--radius",
        "0.035",
        "-o",
        ball.to_str().unwrap(),
    ]);
    assert!(made.status.success());
    let (trace, glb) = (tmp("trace.csv"), tmp("run.glb"));
    let out = graspkit(&[
        "frog",
        "grasp",
        "--object",
        ball.to_str().unwrap(),
        "--mode",
        "soft",
        "--epsilon",
        "0.5",
        "--calibration",
        cal.to_str().unwrap(),
        "--trace",
        trace.to_str().unwrap(),
        "--record",
        glb.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["mode"], "soft");
    assert_eq!(r["grasp_type"], "distal");
    assert_eq!(r["settled"], true);
    let total = r["total_force"].as_f64().unwrap();
    assert!(total > 0.5 && total < 20.0, "{total}");
    let csv = std::fs::read_to_string(&trace).unwrap();
    assert!(csv.starts_with("time,position,excursion,tension,limit,stiffness,finger_stiffness\n"));
    assert_eq!(
        csv.lines().count(),
        r["trace"].as_array().unwrap().len() + 1
    );
    let bytes = std::fs::read(&glb).unwrap();
    assert_eq!(&bytes[..4], b"glTF");
}

#[test]
fn pull_writes_the_holding_curve_as_csv_and_svg() {
    let can = tmp("can.stl");
    let made = graspkit(&[
        "mesh",
        "make",
        "cylinder",
        "--radius",
        "0.035",
        "--height",
        "0.1",
        "-o",
        can.to_str().unwrap(),
    ]);
    assert!(made.status.success());
    let (csv, svg) = (tmp("pull.csv"), tmp("pull.svg"));
    let out = graspkit(&[
        "frog",
        "pull",
        "--object",
        can.to_str().unwrap(),
        "--mode",
        "hard",
        "--speed",
        "0.02",
        "--mu",
        "1.0",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let pulls = r["pulls"].as_array().unwrap();
    assert_eq!(pulls.len(), 1);
    assert_eq!(pulls[0]["mode"], "hard");
    assert_eq!(pulls[0]["end"], "left");
    let peak = pulls[0]["peak"].as_f64().unwrap();
    assert!(peak > 10.0 && peak < 250.0, "{peak}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("mode,time,extension,force,tension,links\n"));
    assert_eq!(
        text.lines().count(),
        pulls[0]["samples"].as_array().unwrap().len() + 1
    );
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg") && plot.contains("holding force (N)"));
}

#[test]
fn a_grasp_with_viscoelastic_flexures_reports_its_force_before_and_after_the_hold() {
    let ball = tmp("visco_ball.stl");
    let made = graspkit(&[
        "mesh",
        "make",
        "sphere",
        "--radius",
        "0.035",
        "-o",
        ball.to_str().unwrap(),
    ]);
    assert!(made.status.success());
    let out = graspkit(&[
        "frog",
        "grasp",
        "--object",
        ball.to_str().unwrap(),
        "--flexure-model",
        "reference",
        "--hold",
        "1",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["hold"], 1.0);
    let (closed, held) = (
        r["closed_force"].as_f64().unwrap(),
        r["total_force"].as_f64().unwrap(),
    );
    assert!(
        closed > 10.0 && (held - closed).abs() < 0.2 * closed,
        "{closed} -> {held}"
    );
}
