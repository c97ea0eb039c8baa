//! `graspkit db` end to end, and an import killed half-way.

mod common;
use common::*;

use graspkit_database::GraspDb;
use graspkit_grasp_file::*;
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::Duration;

fn tmp(name: &str) -> PathBuf {
    tmp_in("db", name)
}

fn s(p: &std::path::Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn plan_import_review_export() {
    let object = make_box(tmp("box.stl"), "0.06,0.05,0.12");
    let db = tmp("flow.db");
    let out = graspkit(&[
        "plan",
        "--object",
        s(&object),
        "--gripper",
        "robotiq-2f85",
        "--grasps",
        "12",
        "--quiet",
        "--db",
        s(&db),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("imported 12 grasps"),
        "{}",
        stderr(&out)
    );
    let list = graspkit(&["db", "list", "--db", s(&db), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&list.stdout).unwrap();
    assert_eq!(v[0]["name"], "box");
    assert_eq!(v[0]["grippers"][0]["grasps"], 12);
    let check = json(&graspkit(&["db", "check", "--db", s(&db), "--json"]));
    assert_eq!(
        (check["objects"].as_u64(), check["grasps"].as_u64()),
        (Some(1), Some(12))
    );
    assert_eq!(v[0]["mesh_sha256"].as_str().map(str::len), Some(64));
    // 60 × 50 × 120 mm at 1000 kg/m³; binary STL keeps coordinates as f32 (7 digits).
    assert!(
        (v[0]["mass"].as_f64().unwrap() - 0.36).abs() < 1e-6,
        "{}",
        v[0]["mass"]
    );
    // Reject the two best; the export leaves them out and keeps the order.
    let exported = tmp("flow.json");
    assert!(
        graspkit(&[
            "db",
            "export",
            "--db",
            s(&db),
            "--object",
            "box",
            "-o",
            s(&exported)
        ])
        .status
        .success()
    );
    let before = GraspFile::read(&exported).unwrap();
    let (a, b) = (
        before.grasps[0].id.to_string(),
        before.grasps[1].id.to_string(),
    );
    let out = graspkit(&[
        "db",
        "review",
        "--db",
        s(&db),
        "--reject",
        &a,
        &b,
        "--reason",
        "too close to the edge",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        graspkit(&[
            "db",
            "export",
            "--db",
            s(&db),
            "--object",
            "box",
            "-o",
            s(&exported)
        ])
        .status
        .success()
    );
    let after = GraspFile::read(&exported).unwrap();
    assert_eq!(after.grasps.len(), 10);
    assert_eq!(after.grasps[..], before.grasps[2..]);
    // Importing the export again doubles the grasps; --replace puts it back.
    assert!(
        graspkit(&["db", "import", s(&exported), "--db", s(&db)])
            .status
            .success()
    );
    let d = GraspDb::open(&db).unwrap();
    assert_eq!(d.grasps("box", None, true).unwrap().len(), 22);
    drop(d);
    assert!(
        graspkit(&["db", "import", s(&exported), "--db", s(&db), "--replace"])
            .status
            .success()
    );
    assert_eq!(
        GraspDb::open(&db)
            .unwrap()
            .grasps("box", None, true)
            .unwrap()
            .len(),
        10
    );
}

#[test]
fn bad_database_requests_exit_2() {
    let db = tmp("bad.db");
    let junk = tmp("junk.db");
    std::fs::write(
        &junk,
        "this is not sqlite, just text that is long enough to be read as a header....",
    )
    .unwrap();
    let dir = std::env::temp_dir();
    let bad_file = tmp("bad.yaml");
    std::fs::write(&bad_file, "format: graspkit.grasps/7\n").unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["db", "export", "--db", s(&db), "--object", "ghost"],
            "no object 'ghost'",
        ),
        (
            vec!["db", "review", "--db", s(&db), "--accept", "4242"],
            "no grasp with id 4242",
        ),
        (vec!["db", "list", "--db", s(&junk)], "junk.db"),
        (
            vec!["db", "import", s(&bad_file), "--db", s(&db)],
            "bad.yaml",
        ),
        (vec!["db", "list", "--db", s(&dir)], "is a directory"),
    ];
    for (args, what) in cases {
        let out = graspkit(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(what),
            "expected '{what}' in {}",
            stderr(&out)
        );
    }
}

/// 100,000 grasps with two contacts each, written as JSON.
fn big_file(path: &std::path::Path) -> usize {
    let n = 100_000;
    let contact = |y: f64| ContactRecord {
        link: "pad".into(),
        point: Xyz { x: 0.0, y, z: 0.1 },
        normal: Xyz {
            x: 0.0,
            y: -y.signum(),
            z: 0.0,
        },
    };
    let f = GraspFile {
        format: FORMAT.into(),
        object: ObjectInfo {
            name: "big".into(),
            mesh: "big.stl".into(),
            scale: 1.0,
            center_of_mass: Xyz {
                x: 0.0,
                y: 0.0,
                z: 0.0,
            },
        },
        gripper: GripperInfo {
            name: "robotiq-2f85".into(),
        },
        quality_model: None,
        grasps: (0..n)
            .map(|i| GraspRecord {
                id: i as u64,
                pose: PoseJson {
                    position: Xyz {
                        x: 1e-6 * i as f64,
                        y: 0.0,
                        z: 0.0,
                    },
                    orientation: QuatXyzw {
                        x: 0.0,
                        y: 0.0,
                        z: 0.0,
                        w: 1.0,
                    },
                },
                joints: BTreeMap::from([("j".to_string(), 0.02)]),
                width: Some(0.04),
                pregrasp_width: Some(0.085),
                pregrasp_joints: None,
                quality: QualityRecord {
                    epsilon: 0.1,
                    volume: 0.01,
                    force_closure: true,
                },
                energy: None,
                contacts: vec![contact(0.02), contact(-0.02)],
                planner: PlannerRecord {
                    name: "antipodal".into(),
                    seed: 1,
                    restart: 0,
                },
                lift: None,
            })
            .collect(),
    };
    f.write(path, Syntax::Json).unwrap();
    n
}

#[test]
fn an_import_killed_half_way_leaves_the_database_as_it_was() {
    let file = tmp("big.json");
    let n = big_file(&file);
    let mut killed = 0;
    for (k, delay_ms) in [30u64, 120, 250, 400, 600, 900, 1300]
        .into_iter()
        .enumerate()
    {
        let db = tmp(&format!("killed{k}.db"));
        // A first, complete import that must survive whatever happens to the second.
        let small = tmp("small.yaml");
        let mut f = GraspFile::read(&file).unwrap();
        f.grasps.truncate(3);
        f.object.name = "small".into();
        f.write(&small, Syntax::Yaml).unwrap();
        assert!(
            graspkit(&["db", "import", s(&small), "--db", s(&db)])
                .status
                .success()
        );
        let mut child = Command::new(env!("CARGO_BIN_EXE_graspkit"))
            .args(["db", "import", s(&file), "--db", s(&db)])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(delay_ms));
        // SIGKILL on Unix: no chance to clean up.
        let _ = child.kill();
        let status = child.wait().unwrap();
        if !status.success() {
            killed += 1;
        }
        let d = GraspDb::open(&db).unwrap();
        assert_eq!(d.integrity_check().unwrap(), "ok");
        assert_eq!(d.grasps("small", None, true).unwrap().len(), 3);
        let big = match d.grasps("big", None, true) {
            Ok(g) => g.len(),
            Err(_) => 0, // the object row was never committed
        };
        assert!(
            big == 0 || big == n,
            "partial import after {delay_ms} ms: {big} grasps"
        );
        drop(d);
        // Each database holds up to 100,000 grasps (~15 MB): left behind they filled the
        // disk over many runs.
        remove_db(&db);
    }
    std::fs::remove_file(&file).unwrap();
    assert!(
        killed >= 3,
        "only {killed} imports were killed before finishing"
    );
}

/// Removes a SQLite database and its journal files.
fn remove_db(db: &std::path::Path) {
    for suffix in ["", "-journal", "-wal", "-shm"] {
        let mut p = db.as_os_str().to_owned();
        p.push(suffix);
        let _ = std::fs::remove_file(p);
    }
}

#[test]
fn select_picks_a_reachable_grasp_and_explains_the_rest() {
    let object = make_box(tmp("sel_box.stl"), "0.05,0.06,0.12");
    let db = tmp("sel.db");
    let out = graspkit(&[
        "plan",
        "--object",
        s(&object),
        "--gripper",
        "panda-hand",
        "--grasps",
        "40",
        "--quiet",
        "--db",
        s(&db),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let config = tmp("select.yaml");
    std::fs::write(
        &config,
        "robot: {builtin: panda}\nheuristics:\n  - {type: joint_space_filter, margin: 0.05}\n  - {type: collision_filter, pregrasp_offset: 0.1}\n  - {type: euclidean_distance, weight: 1.0}\n  - {type: quality, weight: 1.0}\nmode: best\n",
    )
    .unwrap();
    let scene = tmp("table.yaml");
    std::fs::write(
        &scene,
        "objects:\n  - {name: table, type: box, size: {x: 1.2, y: 1.2, z: 0.04}, pose: {position: {x: 0.55, y: 0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}}\n",
    )
    .unwrap();
    let seen = tmp("seen.json");
    std::fs::write(&seen, r#"{"position": {"x": 0.55, "y": 0, "z": 0.06}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#).unwrap();
    let out = graspkit(&[
        "select",
        "--db",
        s(&db),
        "--object",
        "sel_box",
        "--object-pose",
        s(&seen),
        "--config",
        s(&config),
        "--scene",
        s(&scene),
        "--top",
        "3",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["gripper"], "panda-hand");
    assert_eq!(v["candidates"], 40);
    let ranked = v["ranked"].as_array().unwrap();
    let feasible: Vec<_> = ranked
        .iter()
        .filter(|r| r["status"] == "feasible")
        .collect();
    assert_eq!(feasible.len(), 3);
    assert_eq!(v["best"], feasible[0]["grasp_id"]);
    assert_eq!(
        feasible[0]["detail"]["arm_joints"]
            .as_array()
            .unwrap()
            .len(),
        7
    );
    for r in ranked.iter().filter(|r| r["status"] == "rejected") {
        assert!(!r["detail"]["reason"].as_str().unwrap().is_empty());
    }
    // Bad inputs: an unknown object, a non-unit pose, a broken config.
    let bad_pose = seen.with_extension("bad.json");
    std::fs::write(&bad_pose, r#"{"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 2}}"#).unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--object", "ghost", "--object-pose", s(&seen)],
            "no object 'ghost'",
        ),
        (
            vec!["--object", "sel_box", "--object-pose", s(&bad_pose)],
            "orientation",
        ),
    ];
    for (extra, what) in cases {
        let mut args = vec!["select", "--db", s(&db), "--config", s(&config)];
        args.extend(extra);
        let out = graspkit(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(what),
            "expected '{what}' in {}",
            stderr(&out)
        );
    }
}

#[test]
fn select_with_a_motion_plan_returns_the_arm_trajectory_in_clutter() {
    let dir = tmp("motion");
    std::fs::create_dir_all(&dir).unwrap();
    // The examples' box: `box` in examples/clutter_scene.yaml, seen at box_seen_pose.json.
    let object = make_box(dir.join("box.stl"), "0.06,0.05,0.12");
    let db = dir.join("grasps.db");
    remove_db(&db);
    let out = graspkit(&[
        "plan",
        "--object",
        s(&object),
        "--gripper",
        "panda-hand",
        "--grasps",
        "100",
        "--quiet",
        "--db",
        s(&db),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let ex = examples();
    let (config, scene, seen) = (
        ex.join("select_motion.yaml"),
        ex.join("clutter_scene.yaml"),
        ex.join("box_seen_pose.json"),
    );
    let select = |extra: &[&str]| {
        let mut args = vec![
            "select",
            "--db",
            s(&db),
            "--object",
            "box",
            "--object-pose",
            s(&seen),
            "--config",
            s(&config),
            "--scene",
            s(&scene),
        ];
        args.extend(extra);
        graspkit(&args)
    };
    let v = json(&select(&["--target", "box", "--json"]));
    let best = v["ranked"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["status"] == "feasible")
        .expect("a feasible grasp");
    assert_eq!(v["best"], best["grasp_id"]);
    let m = &best["detail"]["motion"];
    assert_eq!(m["joint_names"].as_array().unwrap().len(), 7);
    // From the Panda's home configuration (the configuration gives no current joints) …
    let home = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let first: Vec<f64> = serde_json::from_value(m["transit"][0].clone()).unwrap();
    assert_eq!(first, home);
    // … through the grasp's IK solution, timed in order.
    let arm: Vec<f64> = serde_json::from_value(best["detail"]["arm_joints"].clone()).unwrap();
    let approach = m["approach"].as_array().unwrap();
    assert_eq!(
        serde_json::from_value::<Vec<f64>>(approach.last().unwrap().clone()).unwrap(),
        arm
    );
    let t: Vec<f64> = m["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["t"].as_f64().unwrap())
        .collect();
    assert!(t.windows(2).all(|w| w[0] <= w[1]) && t[0] == 0.0);
    assert_eq!(*t.last().unwrap(), m["duration"].as_f64().unwrap());
    // Without --target the box is an obstacle the hand may not touch; the CLI says why.
    let out = select(&[]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("note: the scene object 'box' holds the object's origin"),
        "{}",
        stderr(&out)
    );
    assert_user_error(
        &select(&["--target", "crate"]),
        "target: the scene has no object named 'crate'",
    );
    remove_db(&db);
}

#[test]
fn simulate_lift_stores_its_verdicts_only_on_the_grasps_it_was_given() {
    let object = make_box(tmp("lift_box.stl"), "0.04,0.05,0.08");
    let db = tmp("lift.db");
    remove_db(&db);
    let planned = tmp("lift_planned.yaml");
    let args = ["--gripper", "robotiq-2f85", "--grasps", "6", "--quiet"];
    let out = graspkit(
        &[
            &["plan", "--object", s(&object), "-o", s(&planned)][..],
            &args,
        ]
        .concat(),
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        graspkit(&["db", "import", "--db", s(&db), s(&planned)])
            .status
            .success()
    );
    let exported = tmp("lift_exported.yaml");
    let export = |to: &std::path::Path| {
        let o = graspkit(&[
            "db",
            "export",
            "--db",
            s(&db),
            "--object",
            "lift_box",
            "-o",
            s(to),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        GraspFile::read(to).unwrap()
    };
    export(&exported);
    let lift = |grasps: &std::path::Path| {
        graspkit(&[
            "simulate",
            "lift",
            "--object",
            s(&object),
            "--gripper",
            "robotiq-2f85",
            "--grasps",
            s(grasps),
            "--closing-mode",
            "on_support",
            "--db",
            s(&db),
        ])
    };
    // The plan's own file numbers its grasps 0.., not as the database does: refused, and
    // nothing is written.
    let refused = lift(&planned);
    assert_eq!(refused.status.code(), Some(2), "{}", stderr(&refused));
    assert!(
        stderr(&refused).contains("no grasp with id 0"),
        "{}",
        stderr(&refused)
    );
    assert!(
        export(&tmp("lift_after_refusal.yaml"))
            .grasps
            .iter()
            .all(|g| g.lift.is_none())
    );
    // A grasp moved after the export is another grasp: refused by name.
    let mut moved = GraspFile::read(&exported).unwrap();
    moved.grasps[2].pose.position.x += 0.001;
    let moved_path = tmp("lift_moved.yaml");
    moved.write(&moved_path, Syntax::Yaml).unwrap();
    let refused = lift(&moved_path);
    assert_eq!(refused.status.code(), Some(2), "{}", stderr(&refused));
    assert!(
        stderr(&refused).contains("at another pose"),
        "{}",
        stderr(&refused)
    );
    // Grasps 0 and 1 came before the moved one: rolled back with it.
    assert!(
        export(&tmp("lift_after_moved.yaml"))
            .grasps
            .iter()
            .all(|g| g.lift.is_none())
    );
    // The exported file: every grasp gets its verdict, as the run printed it.
    let out = lift(&exported);
    assert!(out.status.success(), "{}", stderr(&out));
    let back = export(&tmp("lift_back.yaml"));
    let held = back
        .grasps
        .iter()
        .filter(|g| g.lift.as_ref().is_some_and(|l| l.verdict == "held"))
        .count();
    assert!(
        back.grasps
            .iter()
            .all(|g| g.lift.as_ref().is_some_and(|l| l.force == 40.0))
    );
    assert!(
        stderr(&out).contains(&format!("{held} of 6 grasps held")),
        "{held}: {}",
        stderr(&out)
    );
    let list = graspkit(&["db", "list", "--db", s(&db)]);
    let text = String::from_utf8_lossy(&list.stdout).to_string();
    assert!(
        text.contains(&format!("6 lift-tested, {held} held")),
        "{text}"
    );
}
