//! Exit codes, as a table: each failure case of the CLI, the code it must exit with, and a
//! piece of the message that must name the file, field or flag. Codes: 2 for bad input or
//! usage (including missing and damaged files), 1 for failures the user could not have
//! prevented (the database engine failing, stdout unwritable).

mod common;
use common::*;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

struct Case {
    what: &'static str,
    args: Vec<String>,
    code: i32,
    message: String,
}

fn case(what: &'static str, args: &[&str], code: i32, message: &str) -> Case {
    Case {
        what,
        args: args.iter().map(|s| s.to_string()).collect(),
        code,
        message: message.to_string(),
    }
}

/// Files the cases use, made once in a fresh folder.
struct Fixture {
    dir: PathBuf,
}

impl Fixture {
    fn new() -> Fixture {
        let dir = tmp_in("exit", "files");
        std::fs::create_dir_all(&dir).unwrap();
        let f = Fixture { dir };
        make_box(f.path("box.stl"), "0.05,0.06,0.1");
        let out = graspkit(&[
            "plan",
            "--object",
            &f.s("box.stl"),
            "--gripper",
            "robotiq-2f85",
            "--grasps",
            "4",
            "--restarts",
            "16",
            "--quiet",
            "--out",
            &f.s("box.yaml"),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        let out = graspkit(&["db", "import", &f.s("box.yaml"), "--db", &f.s("good.db")]);
        assert!(out.status.success(), "{}", stderr(&out));
        f.write(
            "junk.db",
            "this is not an SQLite database, it is a text file\n",
        );
        f.write(
            "bad.stl",
            "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zz\n",
        );
        f.write("unit.json", r#"{"position": {"x": 0, "y": 0, "z": 0.1}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#);
        f.write("long.json", r#"{"position": {"x": 0, "y": 0, "z": 0.1}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 3}}"#);
        f.write("huge.json", r#"{"position": {"x": 1e999, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#);
        f.write("joint.json", r#"{"position": {"x": 0, "y": 0, "z": 0.1}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}, "joints": {"elbow": 1}}"#);
        f.write(
            "select_bad.yaml",
            "robot: {builtin: r2d2}\nheuristics: []\nmode: best\n",
        );
        let select = std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/select.yaml"),
        )
        .unwrap();
        f.write("select.yaml", &select);
        f.write("scene_bad.yaml", "objects:\n  - {name: shelf, type: box, pose: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}}\n");
        f.write(
            "module_bad.yaml",
            "length: 0.08\nwidth: 0.05\ntorque_limit: -1\nmass: 0.06\nrange: 1.5\n",
        );
        f.write("old_format.yaml", "format: graspkit.grasps/7\n");
        f.write(
            "contacts_bad.json",
            r#"{"center_of_mass": {"x": 0, "y": 0, "z": 0}, "torque_scale": 0, "contacts": []}"#,
        );
        graspkit_database::testing::set_user_version(&f.path("future.db"), 99).unwrap();
        // A database whose grasps table is gone: the engine fails on a valid file.
        std::fs::copy(f.path("good.db"), f.path("broken.db")).unwrap();
        graspkit_database::testing::execute(&f.path("broken.db"), "DROP TABLE grasps;").unwrap();
        f
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    fn s(&self, name: &str) -> String {
        self.path(name).display().to_string()
    }

    fn write(&self, name: &str, text: &str) {
        std::fs::write(self.path(name), text).unwrap();
    }
}

fn cases(f: &Fixture) -> Vec<Case> {
    let (bx, grasps, good) = (f.s("box.stl"), f.s("box.yaml"), f.s("good.db"));
    let select = |db: &str, pose: &str| {
        vec![
            "select".to_string(),
            "--db".into(),
            db.into(),
            "--object".into(),
            "box".into(),
            "--object-pose".into(),
            pose.into(),
            "--config".into(),
            f.s("select.yaml"),
        ]
    };
    let mut v = vec![
        case(
            "missing mesh",
            &["mesh", "info", "/nonexistent/x.stl"],
            2,
            "/nonexistent/x.stl",
        ),
        case(
            "malformed mesh",
            &["mesh", "info", &f.s("bad.stl")],
            2,
            "bad.stl",
        ),
        case(
            "a directory as mesh",
            &["mesh", "info", &f.s("")],
            2,
            "files",
        ),
        case(
            "zero scale",
            &["mesh", "info", &bx, "--scale", "0"],
            2,
            "--scale",
        ),
        case(
            "NaN density",
            &["mesh", "info", &bx, "--density", "NaN"],
            2,
            "--density",
        ),
        case(
            "unknown shape",
            &["mesh", "make", "teapot", "-o", "t.stl"],
            2,
            "teapot",
        ),
        case(
            "box of two sides",
            &["mesh", "make", "box", "--size", "0.1,0.2", "-o", "t.stl"],
            2,
            "three lengths",
        ),
        case(
            "a box as large as a galaxy",
            &["mesh", "make", "box", "--size", "1e308,1,1", "-o", "t.stl"],
            2,
            "size (x) must be at most",
        ),
        case(
            "infinite box side",
            &["mesh", "make", "box", "--size", "inf,1,1", "-o", "t.stl"],
            2,
            "--size",
        ),
        case(
            "contacts file with zero torque scale",
            &["quality", &f.s("contacts_bad.json")],
            2,
            "torque_scale",
        ),
        case(
            "unknown gripper",
            &["gripper", "show", "hand-of-god"],
            2,
            "unknown gripper 'hand-of-god'",
        ),
        case(
            "missing URDF",
            &["gripper", "show", "/nonexistent/hand.urdf"],
            2,
            "/nonexistent/hand.urdf",
        ),
        case(
            "non-unit quaternion",
            &[
                "grasp",
                "eval",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--pose",
                &f.s("long.json"),
            ],
            2,
            "orientation: quaternion norm is 3.000000",
        ),
        case(
            "position out of range",
            &[
                "grasp",
                "eval",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--pose",
                &f.s("huge.json"),
            ],
            2,
            "huge.json",
        ),
        case(
            "unknown joint",
            &[
                "grasp",
                "eval",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--pose",
                &f.s("joint.json"),
            ],
            2,
            "joints.elbow",
        ),
        case(
            "scene export format",
            &[
                "grasp",
                "eval",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--pose",
                &f.s("unit.json"),
                "--export",
                "x.dae",
            ],
            2,
            ".glb or .obj",
        ),
        case(
            "antipodal on a hand",
            &[
                "plan",
                "--object",
                &bx,
                "--gripper",
                "barrett",
                "--planner",
                "antipodal",
            ],
            2,
            "needs a parallel jaw",
        ),
        case(
            "unknown contact set",
            &[
                "plan",
                "--object",
                &bx,
                "--gripper",
                "velvet",
                "--contacts",
                "tentacle",
            ],
            2,
            "no contact set 'tentacle'",
        ),
        case(
            "--json without --out",
            &[
                "plan",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--json",
            ],
            2,
            "needs --out",
        ),
        case(
            "negative friction",
            &[
                "plan",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--mu=-1",
            ],
            2,
            "--mu",
        ),
        case(
            "a hundred thousand threads",
            &[
                "plan",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--threads",
                "100000",
            ],
            2,
            "--threads",
        ),
        case(
            "grasp file of another format",
            &["db", "import", &f.s("old_format.yaml"), "--db", &good],
            2,
            "old_format.yaml",
        ),
        case(
            "not a database",
            &["db", "list", "--db", &f.s("junk.db")],
            2,
            "junk.db",
        ),
        case(
            "a database from the future",
            &["db", "list", "--db", &f.s("future.db")],
            2,
            "schema version 99",
        ),
        case(
            "a directory as database",
            &["db", "list", "--db", &f.s("")],
            2,
            "is a directory",
        ),
        case(
            "no such object",
            &["db", "export", "--db", &good, "--object", "ghost"],
            2,
            "no object 'ghost'",
        ),
        case(
            "no such grasp",
            &["db", "review", "--db", &good, "--reject", "4242"],
            2,
            "no grasp with id 4242",
        ),
        case(
            "database engine failure",
            &["db", "export", "--db", &f.s("broken.db"), "--object", "box"],
            1,
            "grasps",
        ),
        case(
            "unknown arm",
            &[
                "select",
                "--db",
                &good,
                "--object",
                "box",
                "--object-pose",
                &f.s("unit.json"),
                "--config",
                &f.s("select_bad.yaml"),
            ],
            2,
            "r2d2",
        ),
        case(
            "bad design module",
            &[
                "design",
                "--object",
                &bx,
                "--module",
                &f.s("module_bad.yaml"),
            ],
            2,
            "torque_limit",
        ),
        case(
            "record format",
            &[
                "simulate",
                "lift",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--grasps",
                &grasps,
                "--record",
                "x.txt",
            ],
            2,
            ".json or .glb",
        ),
        case(
            "record id not in the file",
            &[
                "simulate",
                "lift",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--grasps",
                &grasps,
                "--record",
                &f.s("r.json"),
                "--record-id",
                "77",
            ],
            2,
            "--record-id 77",
        ),
        case(
            "pull-in without belts",
            &[
                "simulate",
                "pull-in",
                "--object",
                &bx,
                "--gripper",
                "robotiq-2f85",
                "--pose",
                &f.s("unit.json"),
            ],
            2,
            "belts",
        ),
        case("unknown command", &["frobnicate"], 2, "frobnicate"),
    ];
    let mut scene = select(&good, &f.s("unit.json"));
    scene.extend(["--scene".to_string(), f.s("scene_bad.yaml")]);
    v.push(Case {
        what: "scene box without size",
        args: scene,
        code: 2,
        message: "shelf: a box needs 'size'".into(),
    });
    let bad_pose = select(&good, &f.s("long.json"));
    v.push(Case {
        what: "selection pose",
        args: bad_pose,
        code: 2,
        message: "orientation".into(),
    });
    v
}

#[test]
fn every_failure_maps_to_its_exit_code_and_names_the_place() {
    let f = Fixture::new();
    let cases = cases(&f);
    assert!(cases.len() >= 20);
    let mut wrong = Vec::new();
    for c in &cases {
        let args: Vec<&str> = c.args.iter().map(String::as_str).collect();
        let out = graspkit(&args);
        let err = stderr(&out);
        let ok = out.status.code() == Some(c.code)
            && err.contains(&c.message)
            && !err.contains("panicked");
        if !ok {
            wrong.push(format!(
                "{}: exit {:?}, expected {} with '{}'; stderr: {}",
                c.what,
                out.status.code(),
                c.code,
                c.message,
                err.trim()
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} cases wrong:\n{}",
        wrong.len(),
        cases.len(),
        wrong.join("\n")
    );
}

/// Results that cannot be written (a full disk) are the system's failure: exit 1.
#[test]
fn an_unwritable_stdout_exits_1() {
    let dir = tmp_in("exit", "full");
    std::fs::create_dir_all(&dir).unwrap();
    let mesh = make_box(dir.join("b.stl"), "0.05,0.05,0.05");
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system: nothing to check
    };
    let out = Command::new(env!("CARGO_BIN_EXE_graspkit"))
        .args(["mesh", "info", mesh.to_str().unwrap(), "--json"])
        .stdout(Stdio::from(full))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("cannot write to stdout"),
        "{}",
        stderr(&out)
    );
}
