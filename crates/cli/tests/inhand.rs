//! `graspkit inhand`: belt primitives and capability end to end.

mod common;
use common::*;

fn ball() -> String {
    let p = make_mesh(
        tmp_in("inhand", "ball.stl"),
        "sphere",
        &["--radius", "0.025"],
    );
    p.display().to_string()
}

#[test]
fn a_pitch_half_turn_on_a_ball_reaches_its_target_in_closed_loop() {
    let ball = ball();
    let args = [
        "inhand",
        "primitive",
        "--object",
        &ball,
        "--mass",
        "0.05",
        "--mu",
        "0.5",
        "--primitive",
        "pitch",
        "--amount",
        "3.14159",
        "--trials",
        "2",
        "--seed",
        "3",
        "--perturb-mm",
        "1",
        "--perturb-deg",
        "3",
        "--json",
    ];
    let out = graspkit(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    let r = json(&out);
    assert_eq!(r["primitive"], "pitch");
    assert_eq!(r["mode"], "closed");
    assert_eq!(r["finished"], 2, "{r}");
    for t in r["trials"].as_array().unwrap() {
        let pitch = t["change"]["pitch"].as_f64().unwrap();
        // The controller stops within 0.03 rad; roll runs free during a pitch (as in the
        // thesis), so the error from the expected grasp is not bounded here.
        assert!((pitch - std::f64::consts::PI).abs() < 0.06, "{t}");
        assert!(t["error"].as_f64().unwrap() > 0.0, "{t}");
        assert!(t["X_GO_end"]["orientation"]["w"].is_number());
    }
    // The same seed gives the same report.
    let again = graspkit(&args);
    assert_eq!(json(&again), r);
}

#[test]
fn open_loop_translation_prints_a_table_and_records_its_run() {
    let ball = ball();
    let record = tmp_in("inhand", "translate.json");
    let out = graspkit(&[
        "inhand",
        "primitive",
        "--object",
        &ball,
        "--mass",
        "0.05",
        "--primitive",
        "translate",
        "--amount",
        "-0.01",
        "--open-loop",
        "--record",
        record.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("translate by -0.01 m, open loop"), "{text}");
    assert!(text.contains("1 of 1 finished holding"), "{text}");
    let run: serde_json::Value = serde_json::from_slice(&std::fs::read(&record).unwrap()).unwrap();
    assert_eq!(run["format"], "graspkit.trajectory/1");
    assert_eq!(run["gripper"], "bop");
    let frames = run["trajectory"]["frames"].as_array().unwrap();
    assert!(frames.len() > 100, "{} frames", frames.len());
    // The object ends about 10 mm nearer the palm than it started (the hand points down
    // the object's −z here, G's +z).
    let z = |f: &serde_json::Value| f["object"]["position"]["z"].as_f64().unwrap();
    let moved = z(frames.last().unwrap()) - z(&frames[0]);
    assert!((moved.abs() - 0.01).abs() < 3e-3, "moved {moved}");
}

#[test]
fn capability_says_what_a_heavy_plate_allows() {
    let plate = make_box(tmp_in("inhand", "plate.stl"), "0.06,0.00635,0.06");
    let out = graspkit(&[
        "inhand",
        "capability",
        "--object",
        &plate.display().to_string(),
        "--mass",
        "0.3",
        "--mu",
        "0.46",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let r = json(&out);
    let p = r["primitives"].as_array().unwrap();
    assert_eq!(p[0]["primitive"], "translate");
    assert_eq!(p[0]["feasible"], true);
    // 18.4 N of sliding friction at μ 0.46 and 40 N.
    assert!(
        (p[0]["available"].as_f64().unwrap() - 18.4).abs() < 0.5,
        "{r}"
    );
    assert_eq!(p[1]["primitive"], "pitch");
    assert_eq!(p[1]["feasible"], false, "{r}");
}

#[test]
fn bad_in_hand_requests_are_user_errors() {
    let ball = ball();
    let base = [
        "inhand",
        "primitive",
        "--object",
        ball.as_str(),
        "--primitive",
        "roll",
    ];
    for (extra, what) in [
        (vec!["--amount", "1e308"], "amount"),
        (vec!["--amount", "1", "--gripper", "robotiq-2f85"], "belts"),
        (vec!["--amount", "1", "--trials", "0"], "trials"),
        (vec!["--amount", "1", "--perturb-mm", "500"], "perturbation"),
    ] {
        let mut args = base.to_vec();
        args.extend(extra.iter().copied());
        assert_user_error(&graspkit(&args), what);
    }
    let out = graspkit(&["inhand", "capability", "--object", "/dev/zero"]);
    assert_user_error(&out, "/dev/zero");
}

fn pose_file(name: &str, q: [f64; 4], z: f64) -> String {
    let p = tmp_in("inhand", name);
    let text = format!(
        "{{\"position\": {{\"x\": 0, \"y\": 0, \"z\": {z}}}, \"orientation\": {{\"x\": {}, \"y\": {}, \"z\": {}, \"w\": {}}}, \"joints\": {{}}}}",
        q[0], q[1], q[2], q[3]
    );
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn a_ball_is_planned_from_one_grasp_to_another() {
    let ball = ball();
    let a = pose_file("a.json", [0.0, 0.0, 0.0, 1.0], 0.0);
    let b = pose_file("b.json", [0.3, 0.2, 0.1, 0.927], 0.0);
    let out = graspkit(&[
        "inhand", "plan", "--object", &ball, "--from", &a, "--to", &b, "--json",
    ]);
    let all = json(&out);
    let r = &all["plan"];
    assert_eq!(r["solved"], true, "{r}");
    assert!(r["error"].as_f64().unwrap() < 0.005);
    assert!(all["execution"].is_null());
    let steps = r["steps"].as_array().unwrap();
    assert!(!steps.is_empty());
    assert!(["translate", "pitch", "roll"].contains(&steps[0]["primitive"].as_str().unwrap()));
    // --execute runs the same plan in physics and says how far each step lands.
    let out = graspkit(&[
        "inhand",
        "plan",
        "--object",
        &ball,
        "--from",
        &a,
        "--to",
        &b,
        "--execute",
        "--mass",
        "0.02",
        "--json",
    ]);
    let e = json(&out);
    assert_eq!(
        e["plan"]["steps"], r["steps"],
        "the same seed plans the same"
    );
    let run = &e["execution"];
    assert_eq!(run["steps"].as_array().unwrap().len(), steps.len());
    assert_eq!(run["held"], true, "{run}");
    assert!(run["error"].as_f64().unwrap().is_finite());
    // A grasp 20 cm up the fingers is off the belts: a user error naming the file.
    let far = pose_file("far.json", [0.0, 0.0, 0.0, 1.0], 0.2);
    let out = graspkit(&[
        "inhand", "plan", "--object", &ball, "--from", &far, "--to", &b,
    ]);
    assert_user_error(&out, "far.json");
}

#[test]
fn a_plan_is_written_and_its_run_recorded() {
    let ball = ball();
    let a = pose_file("wa.json", [0.0, 0.0, 0.0, 1.0], 0.0);
    let b = pose_file("wb.json", [0.3, 0.2, 0.1, 0.927], 0.0);
    let (yaml, run) = (tmp_in("inhand", "plan.yaml"), tmp_in("inhand", "run.json"));
    let glb = tmp_in("inhand", "run.glb");
    let plan = |extra: &[&str]| {
        let mut args = vec![
            "inhand", "plan", "--object", &ball, "--from", &a, "--to", &b,
        ];
        args.extend_from_slice(extra);
        graspkit(&args)
    };
    let (y, r, g) = (
        yaml.to_str().unwrap(),
        run.to_str().unwrap(),
        glb.to_str().unwrap(),
    );
    let out = plan(&[
        "--execute",
        "--mass",
        "0.02",
        "--out",
        y,
        "--record",
        r,
        "--json",
    ]);
    let printed = json(&out);
    assert!(stderr(&out).contains("wrote"), "{}", stderr(&out));
    // The file holds the report the command printed, in YAML.
    let text = std::fs::read_to_string(&yaml).unwrap();
    let written: serde_json::Value = serde_saphyr::from_str(&text).unwrap();
    assert_eq!(written["plan"]["steps"], printed["plan"]["steps"]);
    assert_eq!(written["execution"]["held"], printed["execution"]["held"]);
    // The recording: the run's frames, every link in each.
    let rec: serde_json::Value = serde_json::from_slice(&std::fs::read(&run).unwrap()).unwrap();
    assert_eq!(rec["format"], "graspkit.trajectory/1");
    let t = &rec["trajectory"];
    let frames = t["frames"].as_array().unwrap();
    assert!(frames.len() > 10);
    let links = t["links"].as_array().unwrap().len();
    assert!(
        frames
            .iter()
            .all(|f| f["links"].as_array().unwrap().len() == links)
    );
    // An animated glTF the same way.
    assert!(plan(&["--execute", "--record", g]).status.success());
    assert_eq!(&std::fs::read(&glb).unwrap()[..4], b"glTF");
    // A recording needs the run; unknown formats are refused before planning.
    assert_user_error(&plan(&["--record", r]), "--execute");
    assert_user_error(&plan(&["--out", "plan.txt"]), ".json or .yaml");
    assert_user_error(
        &plan(&["--execute", "--record", "run.txt"]),
        ".json or .glb",
    );
}

#[test]
fn a_cubes_modes_are_listed_and_a_plan_between_two_is_refused() {
    let cube = make_box(tmp_in("inhand", "cube.stl"), "0.05,0.05,0.05");
    let cube = cube.to_str().unwrap();
    let modes_of = |extra: &[&str]| {
        let mut args = vec!["inhand", "modes", "--object", cube, "--grasps", "60"];
        args.extend_from_slice(extra);
        graspkit(&args)
    };
    let out = modes_of(&["--connect", "1", "--json"]);
    let r = json(&out);
    let modes = r["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6, "{r}");
    assert_eq!(r["patches"], 6);
    assert_eq!(r["cross_mode"]["refused"], true);
    let total: u64 = modes.iter().map(|m| m["grasps"].as_u64().unwrap()).sum();
    assert_eq!(total, r["grasps"].as_u64().unwrap());
    // Each mode names the opposite faces it holds.
    for m in modes {
        let [a, b] = [&m["normals_O"][0], &m["normals_O"][1]];
        for k in ["x", "y", "z"] {
            assert_eq!(a[k].as_f64().unwrap(), -b[k].as_f64().unwrap(), "{m}");
        }
    }
    let text = modes_of(&["--connect", "0"]);
    assert!(text.status.success());
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("6 modes among 60 valid grasps"), "{text}");
    assert!(text.contains("-x | +x"), "{text}");
    // The cube gripped on its x faces, then on its y faces: refused as unreachable.
    let a = pose_file("ma.json", [0.0, 0.0, 0.0, 1.0], 0.0);
    let b = pose_file(
        "mb.json",
        [
            0.0,
            0.0,
            std::f64::consts::FRAC_1_SQRT_2,
            std::f64::consts::FRAC_1_SQRT_2,
        ],
        0.0,
    );
    let out = graspkit(&["inhand", "plan", "--object", cube, "--from", &a, "--to", &b]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("unreachable: the start is in mode"),
        "{text}"
    );
    for (extra, what) in [
        (vec!["--grasps", "0"], "grasps"),
        (vec!["--plan-time", "1e308"], "plan time"),
        (vec!["--connect", "101"], "connect"),
    ] {
        let mut args = vec!["inhand", "modes", "--object", cube];
        args.extend(extra);
        assert_user_error(&graspkit(&args), what);
    }
    assert_user_error(
        &graspkit(&["inhand", "modes", "--object", "/dev/zero"]),
        "/dev/zero",
    );
}
