//! `graspkit serve` end to end over real sockets: answers, errors, concurrency, shutdown.

mod common;
use common::*;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStderr, Command, Stdio};

fn tmp(name: &str) -> PathBuf {
    tmp_in("serve", name)
}

/// One HTTP/1.1 request; returns (status, body).
fn http(addr: &str, method: &str, path: &str, body: &[u8]) -> (u16, String) {
    http_with(addr, method, path, body, "")
}

/// One HTTP/1.1 request with extra header lines (each ending in CRLF).
fn http_with(addr: &str, method: &str, path: &str, body: &[u8], headers: &str) -> (u16, String) {
    let mut s = TcpStream::connect(addr).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n{headers}Connection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    let _ = s.write_all(body);
    let mut raw = Vec::new();
    let _ = s.read_to_end(&mut raw);
    let text = String::from_utf8_lossy(&raw).into_owned();
    let status: u16 = text
        .split_whitespace()
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    let body = text
        .split_once("\r\n\r\n")
        .map(|(_, b)| b.to_string())
        .unwrap_or_default();
    (status, body)
}

/// Starts `graspkit serve` on a free loopback port; returns the child, its address and
/// its stderr after the "listening" line.
fn start(db: &Path, config: &Path, extra: &[&str]) -> (Child, String, BufReader<ChildStderr>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_graspkit"))
        .args(["serve", "--db"])
        .arg(db)
        .arg("--config")
        .arg(config)
        .args(["--listen", "127.0.0.1:0"])
        .args(extra)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr = line.trim().rsplit("http://").next().unwrap().to_string();
    assert!(line.contains("listening"), "{line}");
    (child, addr, err)
}

/// Stops a server with SIGTERM; returns what it wrote to stderr since.
fn stop(mut child: Child, mut err: BufReader<ChildStderr>) -> String {
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let status = child.wait().unwrap();
    let mut rest = String::new();
    let _ = err.read_to_string(&mut rest);
    assert!(status.success(), "{status:?} {rest}");
    assert!(rest.contains("stopped"), "{rest}");
    rest
}

const POSE: &str = r#"{"position": {"x": 0.55, "y": 0, "z": 0.06}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#;

/// A database with 30 panda-hand grasps of the box `srv_box` and a selection
/// configuration, under `tag`.
fn fixture(tag: &str) -> (PathBuf, PathBuf) {
    std::fs::create_dir_all(tmp(tag)).unwrap();
    let object = make_box(tmp(&format!("{tag}/srv_box.stl")), "0.05,0.06,0.12");
    let s = |p: &PathBuf| p.to_str().unwrap().to_string();
    let db = tmp(&format!("{tag}/srv.db"));
    assert!(
        graspkit(&[
            "plan",
            "--object",
            &s(&object),
            "--gripper",
            "panda-hand",
            "--grasps",
            "30",
            "--quiet",
            "--db",
            &s(&db)
        ])
        .status
        .success()
    );
    let config = tmp(&format!("{tag}/select.yaml"));
    std::fs::write(&config, "robot: {builtin: panda}\nheuristics:\n  - {type: joint_space_filter, margin: 0.05}\n  - {type: collision_filter, pregrasp_offset: 0.1}\n  - {type: euclidean_distance, weight: 1.0}\n  - {type: quality, weight: 1.0}\nmode: first_feasible\n").unwrap();
    (db, config)
}

#[test]
fn the_service_answers_refuses_and_stops_cleanly() {
    let (db, config) = fixture("plain");
    let (child, addr, err) = start(&db, &config, &["--threads", "2"]);

    let (code, body) = http(&addr, "GET", "/health", b"");
    assert_eq!((code, body.contains("ok")), (200, true), "{body}");
    let (code, body) = http(&addr, "GET", "/objects", b"");
    assert_eq!(code, 200);
    assert!(
        body.contains("srv_box") && body.contains("panda-hand"),
        "{body}"
    );

    let request = format!(r#"{{"object": "srv_box", "object_pose": {POSE}, "top": 1}}"#);
    let (code, body) = http(&addr, "POST", "/select", request.as_bytes());
    assert_eq!(code, 200, "{body}");
    let v: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert!(v["best"].is_u64(), "{body}");
    assert_eq!(v["candidates"], 30);

    // Many at once: every answer is the same.
    let answers: Vec<(u16, String)> = std::thread::scope(|sc| {
        let hs: Vec<_> = (0..8)
            .map(|_| {
                sc.spawn(|| {
                    (0..5)
                        .map(|_| http(&addr, "POST", "/select", request.as_bytes()))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(answers.len(), 40);
    for (c, b) in &answers {
        assert_eq!(*c, 200);
        let w: serde_json::Value = serde_json::from_str(b).unwrap();
        assert_eq!(w["best"], v["best"]);
    }

    // Refusals: 4xx with a JSON error, and the server lives on.
    let bad_pose = format!(
        r#"{{"object": "srv_box", "object_pose": {}}}"#,
        POSE.replace("\"w\": 1", "\"w\": 5")
    );
    let huge = vec![b'x'; 2 << 20];
    for (body, want, what) in [
        (br#"{"object": "#.to_vec(), 400, "parse"),
        (format!(r#"{{"object": "ghost", "object_pose": {POSE}}}"#).into_bytes(), 404, "no object 'ghost'"),
        (bad_pose.into_bytes(), 400, "quaternion"),
        (br#"{"object": "srv_box", "object_pose": {"position": {"x": 0, "y": 0, "z": 0}}, "tele": 1}"#.to_vec(), 422, ""),
        (huge, 413, ""),
    ] {
        let (code, text) = http(&addr, "POST", "/select", &body);
        assert_eq!(code, want, "{text}");
        assert!(text.contains(what), "expected '{what}' in {text}");
    }
    wrong_methods_paths_and_counts_get_json_errors(&addr);
    let (code, _) = http(&addr, "GET", "/health", b"");
    assert_eq!(code, 200);

    // SIGTERM: a clean stop; every request was logged with its id, status and latency.
    let log = stop(child, err);
    assert!(log.contains("request_id=r1 "), "{log}");
    assert!(log.contains("path=/select status=200 micros="), "{log}");
}

/// Regressions: a wrong method was an empty 405, an unknown path an empty 404, and
/// `top: 0` was accepted although the API says at least 1.
fn wrong_methods_paths_and_counts_get_json_errors(addr: &str) {
    let (code, text) = http(addr, "GET", "/select", b"");
    assert_eq!(code, 405, "{text}");
    assert!(text.contains("\"error\""), "{text}");
    let (code, text) = http(addr, "GET", "/nowhere", b"");
    assert_eq!(code, 404, "{text}");
    assert!(text.contains("no such endpoint"), "{text}");
    let zero = format!(r#"{{"object": "srv_box", "object_pose": {POSE}, "top": 0}}"#);
    let (code, text) = http(addr, "POST", "/select", zero.as_bytes());
    assert_eq!(code, 400, "{text}");
    assert!(text.contains("top must be at least 1"), "{text}");
}

/// The three file-read attacks, each on an existing and a missing file: the same refusal,
/// naming no server folder. `hidden`: the mesh folder and a mesh outside it.
fn each_attack_reads_the_same(post: &dyn Fn(&str) -> (u16, String), hidden: &[String; 2]) {
    // Each attack, on an existing and on a missing file: the same refusal.
    let pairs = [
        ("/etc/passwd".to_string(), "/etc/no-such-file".to_string()),
        ("../outside.stl".into(), "../no-such.stl".into()),
        (
            hidden[1].clone(),
            hidden[1].replace("outside.stl", "no-such.stl"),
        ),
        ("meshes/../../outside.stl".into(), "missing.stl".into()),
    ];
    for (existing, missing) in &pairs {
        let answer = |p: &str| {
            let (code, body) = post(&scene_request(
                &[("mesh", &format!(r#""path": "{p}""#))],
                "",
            ));
            (code, body.replace(p, "PATH"))
        };
        let (a, b) = (answer(existing), answer(missing));
        assert_eq!(a, b, "{existing} vs {missing}");
        assert_eq!(a.0, 400, "{a:?}");
        assert!(
            a.1.contains("not a mesh file in the service's mesh folder"),
            "{a:?}"
        );
        assert!(
            !a.1.contains(&hidden[0]),
            "the server's folder leaked: {a:?}"
        );
    }
    let urdf = |p: &str| {
        let (code, body) = post(&format!(
            r#"{{"object": "srv_box", "object_pose": {POSE}, "gripper": "{p}"}}"#
        ));
        (code, body.replace(p, "PATH"))
    };
    let existing_urdf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../gripper/assets/franka_panda_hand/panda_hand.urdf");
    assert!(existing_urdf.is_file());
    let (a, b) = (
        urdf(existing_urdf.to_str().unwrap()),
        urdf("/no/such/hand.urdf"),
    );
    assert_eq!(a, b);
    assert!(a.1.contains("this service offers"), "{a:?}");
}

/// A scene of one object of `kind` with the extra JSON fields `fields`.
fn scene_request(objects: &[(&str, &str)], extra: &str) -> String {
    let objects: Vec<String> = objects
        .iter()
        .map(|(kind, fields)| {
            format!(
                r#"{{"type": "{kind}", "pose": {{"position": {{"x": 0.55, "y": 0.4, "z": 0.1}}, "orientation": {{"x": 0, "y": 0, "z": 0, "w": 1}}}}, {fields}}}"#
            )
        })
        .collect();
    format!(
        r#"{{"object": "srv_box", "object_pose": {POSE}, "scene": {{"objects": [{}]}}{extra}}}"#,
        objects.join(", ")
    )
}

/// Regressions (issue 13): a client could make the server open any file (`/etc/passwd`
/// as a scene mesh, `../` out of the folder, an absolute URDF as the gripper) and tell
/// existing files from missing ones by the answer; there was no authentication and no
/// limit on `top` or the scene.
#[test]
fn the_service_reads_only_what_its_operator_allows() {
    let (db, config) = fixture("policy");
    let root = tmp("policy/meshes");
    std::fs::create_dir_all(&root).unwrap();
    make_box(root.join("shelf.stl"), "0.3,0.02,0.3");
    let outside = make_box(tmp("policy/outside.stl"), "0.1,0.1,0.1");
    let token = tmp("policy/token");
    std::fs::write(&token, "s3cret-token-0123456789\n").unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let (child, addr, err) = start(
        &db,
        &config,
        &[
            "--mesh-dir",
            &s(&root),
            "--token-file",
            &s(&token),
            "--max-top",
            "10",
            "--max-scene-objects",
            "2",
            "--log-format",
            "json",
            "--header-timeout",
            "1",
            "--time-budget",
            "1",
        ],
    );
    // A body that never finishes: the budget answers 503 with a JSON error.
    let mut slow = TcpStream::connect(&addr).unwrap();
    slow.set_read_timeout(Some(std::time::Duration::from_secs(20)))
        .unwrap();
    write!(
        slow,
        "POST /select HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100\r\nAuthorization: Bearer s3cret-token-0123456789\r\n\r\n{{"
    )
    .unwrap();
    let mut answer = String::new();
    let _ = slow.read_to_string(&mut answer);
    assert!(answer.starts_with("HTTP/1.1 503"), "{answer}");
    assert!(answer.contains("budget of 1 s"), "{answer}");
    // Regression: a client that connected and sent nothing kept its connection forever
    // (axum's loop set no timer); now it is closed once the header timeout passes.
    let mut idle = TcpStream::connect(&addr).unwrap();
    idle.set_read_timeout(Some(std::time::Duration::from_secs(20)))
        .unwrap();
    let mut buf = [0u8; 16];
    assert_eq!(
        idle.read(&mut buf).unwrap(),
        0,
        "the idle connection was not closed"
    );
    let auth = "Authorization: Bearer s3cret-token-0123456789\r\n";
    let post = |body: &str| http_with(&addr, "POST", "/select", body.as_bytes(), auth);

    // The token: /health is open, the rest needs it.
    assert_eq!(http(&addr, "GET", "/health", b"").0, 200);
    let (code, body) = http(&addr, "GET", "/objects", b"");
    assert_eq!(code, 401, "{body}");
    assert!(body.contains("bearer token"), "{body}");
    let wrong = "Authorization: Bearer s3cret-token-0123456780\r\n";
    assert_eq!(http_with(&addr, "GET", "/objects", b"", wrong).0, 401);
    assert_eq!(http_with(&addr, "GET", "/objects", b"", auth).0, 200);

    // A mesh inside the folder is used; the same request with the token only.
    let good = scene_request(&[("mesh", r#""path": "shelf.stl""#)], "");
    let (code, body) = post(&good);
    assert_eq!(code, 200, "{body}");
    assert_eq!(http(&addr, "POST", "/select", good.as_bytes()).0, 401);

    let hidden = [s(&root), s(&outside)];
    each_attack_reads_the_same(&post, &hidden);

    // Limits.
    let (code, body) = post(&format!(
        r#"{{"object": "srv_box", "object_pose": {POSE}, "top": 11}}"#
    ));
    assert_eq!(code, 400, "{body}");
    assert!(body.contains("top must be at most 10"), "{body}");
    let three = scene_request(
        &[("box", r#""size": {"x": 0.1, "y": 0.1, "z": 0.1}"#); 3],
        "",
    );
    let (code, body) = post(&three);
    assert_eq!(code, 400, "{body}");
    assert!(body.contains("at most 2"), "{body}");
    let far = scene_request(
        &[("box", r#""size": {"x": 1e308, "y": 0.1, "z": 0.1}"#)],
        "",
    );
    let (code, body) = post(&far);
    assert_eq!(code, 400, "{body}");
    assert!(
        body.contains("size.x must be a positive number up to 1000"),
        "{body}"
    );

    let log = stop(child, err);
    assert!(log.contains(r#""status":401"#), "{log}");
    assert!(log.contains(r#""request_id":"r"#), "{log}");
}
