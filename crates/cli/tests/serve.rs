//! `graspkit serve` end to end over real sockets: answers, errors, concurrency, shutdown.

mod common;
use common::*;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn tmp(name: &str) -> PathBuf {
    tmp_in("serve", name)
}

/// One HTTP/1.1 request; returns (status, body).
fn http(addr: &str, method: &str, path: &str, body: &[u8]) -> (u16, String) {
    let mut s = TcpStream::connect(addr).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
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

const POSE: &str = r#"{"position": {"x": 0.55, "y": 0, "z": 0.06}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#;

#[test]
fn the_service_answers_refuses_and_stops_cleanly() {
    let object = make_box(tmp("srv_box.stl"), "0.05,0.06,0.12");
    let s = |p: &PathBuf| p.to_str().unwrap().to_string();
    let db = tmp("srv.db");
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
    let config = tmp("select.yaml");
    std::fs::write(&config, "robot: {builtin: panda}\nheuristics:\n  - {type: joint_space_filter, margin: 0.05}\n  - {type: collision_filter, pregrasp_offset: 0.1}\n  - {type: euclidean_distance, weight: 1.0}\n  - {type: quality, weight: 1.0}\nmode: first_feasible\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_graspkit"))
        .args([
            "serve",
            "--db",
            &s(&db),
            "--config",
            &s(&config),
            "--listen",
            "127.0.0.1:0",
            "--threads",
            "2",
        ])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr = line.trim().rsplit("http://").next().unwrap().to_string();
    assert!(line.contains("listening"), "{line}");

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

    // SIGTERM: a clean stop.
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
