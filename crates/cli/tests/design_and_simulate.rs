//! Design and physics end to end: `design`, `simulate lift`, `plan --validate` and
//! `simulate pull-in`.

mod common;
use common::*;

use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    tmp_in("simulate", name)
}

/// `graspkit <command> --object OBJECT --gripper robotiq-2f85 --grasps GRASPS <extra>`.
fn with_jaw(command: &[&str], object: &str, grasps: &str, extra: &[&str]) -> std::process::Output {
    let mut args = command.to_vec();
    args.extend_from_slice(&[
        "--object",
        object,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        grasps,
    ]);
    args.extend_from_slice(extra);
    graspkit(&args)
}

/// `graspkit plan` of `grasps` grasps of `object` with the robotiq-2f85 into `out`, quiet,
/// with `extra` flags.
fn plan_jaw(object: &str, grasps: &str, out: &str, extra: &[&str]) -> std::process::Output {
    let mut flags = vec!["--out", out, "--quiet"];
    flags.extend_from_slice(extra);
    with_jaw(&["plan"], object, grasps, &flags)
}

#[test]
fn design_finds_a_modular_gripper_for_a_ball_and_exports_it() {
    let ball = design_ball();
    let dir = tmp("designed");
    let out = graspkit(&[
        "design",
        "--object",
        ball.to_str().unwrap(),
        "--export",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let found = &v["found"];
    assert!(found["epsilon"].as_f64().unwrap() >= 0.1, "{v}");
    assert!(found["fingers"].as_array().unwrap().len() >= 2);
    let trials = v["trials"].as_array().unwrap();
    assert!(
        trials[..trials.len() - 1]
            .iter()
            .all(|t| t["epsilon"].as_f64().unwrap() < 0.1)
    );
    // The exported gripper loads back.
    let urdf = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "urdf"))
        .unwrap();
    assert!(
        graspkit(&["gripper", "show", urdf.to_str().unwrap()])
            .status
            .success()
    );
    // ... and so does its best grasp, as a grasp file of that gripper.
    let grasps = dir.join("grasps-design_ball.yaml");
    let file = graspkit_grasp_file::GraspFile::read(&grasps).unwrap();
    assert_eq!(file.grasps.len(), 1);
    assert_eq!(
        file.gripper.name,
        urdf.file_stem().unwrap().to_str().unwrap()
    );
    assert_eq!(
        file.grasps[0].quality.epsilon,
        found["epsilon"].as_f64().unwrap()
    );
}

/// A 40 mm ball for the design tests.
fn design_ball() -> PathBuf {
    let ball = tmp("design_ball.stl");
    assert!(
        graspkit(&[
            "mesh",
            "make",
            "sphere",
            "--radius",
            "0.04",
            "-o",
            ball.to_str().unwrap()
        ])
        .status
        .success()
    );
    ball
}

#[test]
fn design_trials_do_not_depend_on_threads_and_bad_input_is_refused() {
    let ball = design_ball();
    // Thread count does not change the trials (their times aside).
    let trials_on = |threads: &str, extra: &[&str]| {
        let mut args = vec![
            "design",
            "--object",
            ball.to_str().unwrap(),
            "--json",
            "--threads",
            threads,
        ];
        args.extend_from_slice(extra);
        let out = graspkit(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for t in v["trials"].as_array_mut().unwrap() {
            t.as_object_mut().unwrap().remove("seconds");
        }
        v["trials"].clone()
    };
    let sa = ["--planner", "sa", "--sa-restarts", "2", "--twists", "0,90"];
    assert_eq!(trials_on("1", &sa), trials_on("2", &sa));
    let only = trials_on("2", &["--bases", "circular"]);
    assert!(
        only.as_array()
            .unwrap()
            .iter()
            .all(|t| t["base"] == "circular" || t["fingers"].as_array().unwrap().len() == 1),
        "{only}"
    );
    let out = graspkit(&[
        "design",
        "--object",
        ball.to_str().unwrap(),
        "--twists",
        "x",
    ]);
    assert_eq!(out.status.code(), Some(2));
    // The table names its columns.
    let out = graspkit(&["design", "--object", ball.to_str().unwrap(), "-q"]);
    let table = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(table.starts_with("iteration"), "{table}");
    assert!(table.lines().nth(1).unwrap().contains("[1]"), "{table}");
    let out = graspkit(&[
        "design",
        "--object",
        ball.to_str().unwrap(),
        "--q-desired",
        "0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--q-desired"));
    // A module file: a longer, weaker module caps M by its torque.
    let module = tmp("module.yaml");
    let b = ball.to_str().unwrap();
    let m = module.to_str().unwrap();
    std::fs::write(
        &module,
        "length: 0.1\nwidth: 0.04\ntorque_limit: 0.3\nmass: 0.1\nrange: 1.5\n",
    )
    .unwrap();
    let out = graspkit(&[
        "design",
        "--object",
        b,
        "--module",
        m,
        "--json",
        "--max-modules",
        "3",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // τ(M) = 0.1 × 9.80665 × 0.1 × M² / 2 ≤ 0.3 → M ≤ 2.47.
    assert_eq!(v["modules_per_finger"]["max"], 2);
    std::fs::write(
        &module,
        "length: -1\nwidth: 0.04\ntorque_limit: 0.3\nmass: 0.1\nrange: 1.5\n",
    )
    .unwrap();
    let out = graspkit(&["design", "--object", b, "--module", m]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("length must be a positive number"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_papers_ketchup_bottle_is_built_in_and_its_table_is_printed_beside_ours() {
    let run = |extra: &[&str]| {
        let mut args = vec!["design", "--max-modules", "1", "--poses", "4"];
        args.extend_from_slice(extra);
        let out = graspkit(&args);
        assert!(out.status.success(), "{}", stderr(&out));
        out
    };
    let text = String::from_utf8_lossy(&run(&["--object", "ketchup", "-q"]).stdout).into_owned();
    assert!(text.contains("The paper's Table I"), "{text}");
    assert!(text.contains("0.1270") && text.contains("[1, 1]"), "{text}");
    assert!(text.contains("mass and torque assumed"), "{text}");
    let json = |extra: &[&str]| -> serde_json::Value {
        serde_json::from_slice(&run(extra).stdout).unwrap()
    };
    let v = json(&["--object", "ketchup", "--json"]);
    let paper = v["paper_table"].as_array().unwrap();
    assert_eq!(paper.len(), 6);
    assert_eq!(paper[5]["fingers"], serde_json::json!([3]));
    assert_eq!(v["module"]["assumed"], true);
    assert_eq!(v["module"]["mass"], 0.06);
    // Another object, or the bottle among others, is not the paper's experiment.
    let v = json(&["--object", "phone", "--json"]);
    assert!(v["paper_table"].is_null(), "{v}");
    let v = json(&["--object", "ketchup", "--object", "book", "--json"]);
    assert!(v["paper_table"].is_null(), "{v}");
    let v = json(&["--object", "ketchup", "--scale", "2", "--json"]);
    assert!(v["paper_table"].is_null(), "a bottle twice the size: {v}");
    // A module file's values are not assumptions.
    let module = tmp("ketchup-module.yaml");
    std::fs::write(
        &module,
        "length: 0.08\nwidth: 0.05\ntorque_limit: 2.0\nmass: 0.07\nrange: 1.5\n",
    )
    .unwrap();
    let v = json(&[
        "--object",
        "ketchup",
        "--module",
        module.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["module"]["assumed"], false);
    // The built-in objects are written as files too; an unknown bare name is a bad file.
    let file = tmp("aircraft.stl");
    let out = graspkit(&["mesh", "make", "aircraft", "-o", file.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let out = graspkit(&["mesh", "info", file.to_str().unwrap(), "--json"]);
    let info: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(info["watertight"], true, "{info}");
    let out = graspkit(&["design", "--object", "teapot"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("teapot"), "{}", stderr(&out));
}

#[test]
fn simulate_lift_gives_a_verdict_per_grasp_and_records_a_trajectory() {
    let ball = make_mesh(tmp("sim_ball.stl"), "sphere", &["--radius", "0.035"]);
    let b = ball.to_str().unwrap();
    let grasps = tmp("sim_ball_grasps.yaml");
    let gf = grasps.to_str().unwrap();
    let out = plan_jaw(b, "6", gf, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let rec = tmp("sim_ball_lift.json");
    let args = [
        "simulate",
        "lift",
        "--object",
        b,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        gf,
        "--mass",
        "0.2",
        "--json",
    ];
    let on = |threads: &str, extra: &[&str]| {
        let mut v: Vec<&str> = args.to_vec();
        v.extend_from_slice(&["--threads", threads]);
        v.extend_from_slice(extra);
        let out = graspkit(&v);
        assert!(out.status.success(), "{}", stderr(&out));
        let mut j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for g in j["grasps"].as_array_mut().unwrap() {
            g.as_object_mut().unwrap().remove("wall_seconds");
        }
        j["grasps"].clone()
    };
    let one = on("1", &["--record", rec.to_str().unwrap()]);
    assert_eq!(one, on("2", &[]));
    let list = one.as_array().unwrap();
    assert_eq!(list.len(), 6);
    // Planned antipodal grasps of a light ball hold, touching with both fingers.
    assert!(list.iter().all(|g| g["success"] == true), "{one}");
    assert!(list.iter().all(|g| {
        g["contact_links"]
            .as_array()
            .unwrap()
            .iter()
            .any(|l| l == "left_finger")
    }));
    let t: serde_json::Value = serde_json::from_slice(&std::fs::read(&rec).unwrap()).unwrap();
    assert_eq!(t["format"], "graspkit.trajectory/1");
    assert!(t["trajectory"]["frames"].as_array().unwrap().len() > 50);
    let out = graspkit(&[
        "simulate",
        "lift",
        "--object",
        b,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        gf,
        "--record",
        "x.obj",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let out = graspkit(&[
        "simulate",
        "lift",
        "--object",
        b,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        gf,
        "--mass=-1",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("mass"), "{}", stderr(&out));
}

#[test]
fn plan_validate_keeps_lift_survivors() {
    let ball = make_mesh(tmp("validate_ball.stl"), "sphere", &["--radius", "0.035"]);
    let b = ball.to_str().unwrap();
    let out_path = tmp("validate_ball.yaml");
    let o = out_path.to_str().unwrap();
    let out = plan_jaw(b, "5", o, &["--validate", "--mass", "0.2"]);
    assert!(out.status.success(), "{}", stderr(&out));
    // Twice --grasps are planned and tested; --grasps of the survivors are written.
    assert!(
        stderr(&out).contains("lift test: 10 of 10 held") && stderr(&out).contains("in 1 round)"),
        "{}",
        stderr(&out)
    );
    let file = graspkit_grasp_file::GraspFile::read(&out_path).unwrap();
    assert_eq!(file.grasps.len(), 5);
    // A 5 kg ball (49 N) in jaws squeezing 10 N each: μ 0.8 gives at most 16 N of friction.
    let flags = ["--validate", "--mass", "5", "--validate-force", "10"];
    let out = plan_jaw(b, "5", o, &flags);
    assert!(out.status.success(), "{}", stderr(&out));
    // Too few survive, so it plans twice as many again, up to 16 × --grasps: 80 tested.
    let err = stderr(&out);
    assert!(
        err.contains(" of 80 held") && err.contains("80 planned in 4 rounds"),
        "{err}"
    );
    // Friction cannot carry the ball: the few that hold carry it on the hand from below,
    // on the palm (the approach, +z of G, points up in O) or on the lower jaw (the
    // closing axis, y of G, near vertical).
    let file = graspkit_grasp_file::GraspFile::read(&out_path).unwrap();
    assert!(file.grasps.len() <= 5, "{err}");
    for g in &file.grasps {
        let X_OG = graspkit_spatial::Pose::try_from(g.pose).unwrap();
        let up = (X_OG.rotation * graspkit_spatial::Vec3::Z).z;
        let across = (X_OG.rotation * graspkit_spatial::Vec3::Y).z.abs();
        assert!(
            up > 0.5 || across > 0.7,
            "grasp {}: approach {up}, closing axis {across} of +z",
            g.id
        );
    }
}

#[test]
fn pull_in_reports_forces_and_refuses_bad_input() {
    // Pull-in: a 20 mm can held by the Velvet's fingertips.
    let can = make_mesh(
        tmp("pull_can.stl"),
        "cylinder",
        &["--radius", "0.02", "--height", "0.08"],
    );
    let c = can.to_str().unwrap();
    let pose = tmp("pull_pose.json");
    std::fs::write(
        &pose,
        r#"{"position": {"x": 0, "y": -0.045, "z": 0}, "orientation": {"x": -0.5, "y": -0.5, "z": -0.5, "w": 0.5}}"#,
    )
    .unwrap();
    let p = pose.to_str().unwrap();
    let out = graspkit(&[
        "simulate", "pull-in", "--object", c, "--pose", p, "--mass", "0.1", "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let before: Vec<&str> = v["contacts_before"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert!(before.iter().all(|n| n.ends_with("distal")), "{v}");
    assert!(v["travel"].as_f64().unwrap() > 0.02, "{v}");
    assert!(
        v["pull_out_after"].as_f64().unwrap() > 2.0 * v["pull_out_before"].as_f64().unwrap(),
        "{v}"
    );
    // Grippers without belts and broken pose files are refused with exit 2.
    let out = graspkit(&[
        "simulate",
        "pull-in",
        "--object",
        c,
        "--pose",
        p,
        "--gripper",
        "robotiq-2f85",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("no belts"), "{}", stderr(&out));
    std::fs::write(&pose, "{\"position\": {\"x\": 0}}").unwrap();
    let out = graspkit(&["simulate", "pull-in", "--object", c, "--pose", p]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("pull_pose.json"), "{}", stderr(&out));
    // The decomposition option runs on a mug.
    let mug = make_mesh(tmp("sim_mug.stl"), "cup", &[]);
    let m = mug.to_str().unwrap();
    let grasps = tmp("sim_mug.yaml");
    let g = grasps.to_str().unwrap();
    assert!(plan_jaw(m, "4", g, &[]).status.success());
    let out = graspkit(&[
        "simulate",
        "lift",
        "--object",
        m,
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        g,
        "--collision",
        "decomposition",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["collision_parts"].as_u64().unwrap() > 3, "{v}");
    assert!(
        v["grasps"]
            .as_array()
            .unwrap()
            .iter()
            .all(|x| x["failure"] != "penetrates at start"),
        "{v}"
    );
}

/// Verdicts of `simulate lift --json` on `object` with `flags`: (failure or "held",
/// collision parts) per grasp.
fn lift_verdicts(object: &str, grasps: &str, flags: &[&str]) -> Vec<(String, u64)> {
    let mut extra = vec!["--json"];
    extra.extend_from_slice(flags);
    let out = with_jaw(&["simulate", "lift"], object, grasps, &extra);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            let verdict = x["failure"].as_str().unwrap_or("held").to_string();
            (verdict, x["collision_parts"].as_u64().unwrap())
        })
        .collect()
}

#[test]
fn planned_grasps_into_a_concavity_start_clear_of_the_collision_shape() {
    // The planner checks the open hand against the mesh, so it reaches into the cup; its
    // hull fills the cup, so there those grasps start inside the hull (issue 14).
    let cup = make_mesh(tmp("auto_cup.stl"), "cup", &[]);
    let c = cup.to_str().unwrap();
    let grasps = tmp("auto_cup.yaml");
    let g = grasps.to_str().unwrap();
    let out = plan_jaw(c, "20", g, &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    let hull = lift_verdicts(c, g, &["--collision", "hull"]);
    let inside = hull
        .iter()
        .filter(|(v, _)| v == "penetrates at start")
        .count();
    assert!(inside > 0, "{hull:?}");
    // auto (the default) takes the decomposition for exactly those.
    let auto = lift_verdicts(c, g, &[]);
    assert!(
        auto.iter().all(|(v, _)| v != "penetrates at start"),
        "{auto:?}"
    );
    for ((h, _), (a, parts)) in hull.iter().zip(&auto) {
        if h == "penetrates at start" {
            assert!(*parts > 1, "{auto:?}");
        } else {
            assert_eq!((h, *parts), (a, 1), "{hull:?} vs {auto:?}");
        }
    }
}
