//! Exit codes, as a table: each failure case of the CLI, the code it must exit with, and a
//! piece of the message that must name the file, field or flag. Codes: 2 for bad input or
//! usage (including missing and damaged files), 1 for failures the user could not have
//! prevented (the database engine failing, stdout unwritable).

mod common;
use common::*;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// Files the cases use, made once in a fresh folder.
struct Fixture {
    dir: PathBuf,
}

impl Fixture {
    fn new() -> Fixture {
        let dir = tmp_in("exit", "files");
        std::fs::create_dir_all(&dir).unwrap();
        let f = Fixture { dir };
        box_grasps_and_db(&f.dir);
        f.write(
            "junk.db",
            "this is not an SQLite database, it is a text file\n",
        );
        f.write(
            "bad.stl",
            "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zz\n",
        );
        f.write("chirp_gap.csv", "t,angle,torque\n0,0,0\n0.1,0,0\n0.3,0,0\n");
        f.write("chirp_nan.csv", "t,angle,torque\n0,0,0\n0.1,NaN,0\n");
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
        graspkit_database::testing::set_user_version(&f.path("negative.db"), -3).unwrap();
        // A database whose grasps table is gone: refused on open, naming the table.
        std::fs::copy(f.path("good.db"), f.path("broken.db")).unwrap();
        graspkit_database::testing::execute(&f.path("broken.db"), "DROP TABLE grasps;").unwrap();
        std::fs::copy(f.path("good.db"), f.path("typed.db")).unwrap();
        graspkit_database::testing::execute(&f.path("typed.db"), "UPDATE grasps SET px = 'abc';")
            .unwrap();
        // A stored grasp whose quaternion is not a rotation: refused, never used as another.
        std::fs::copy(f.path("good.db"), f.path("bad_pose.db")).unwrap();
        graspkit_database::testing::execute(&f.path("bad_pose.db"), "UPDATE grasps SET qw = 5.0;")
            .unwrap();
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

/// The cases: what, the arguments (`@NAME` is the fixture's file NAME, `@` its folder),
/// the exit code, and a piece of the message.
const CASES: &[(&str, &str, i32, &str)] = &[
    (
        "missing mesh",
        "mesh info /nonexistent/x.stl",
        2,
        "/nonexistent/x.stl",
    ),
    ("malformed mesh", "mesh info @bad.stl", 2, "bad.stl"),
    ("a directory as mesh", "mesh info @", 2, "files"),
    ("zero scale", "mesh info @box.stl --scale 0", 2, "--scale"),
    (
        "NaN density",
        "mesh info @box.stl --density NaN",
        2,
        "--density",
    ),
    ("unknown shape", "mesh make teapot -o t.stl", 2, "teapot"),
    (
        "box of two sides",
        "mesh make box --size 0.1,0.2 -o t.stl",
        2,
        "three lengths",
    ),
    (
        "a galaxy-sized box",
        "mesh make box --size 1e308,1,1 -o t.stl",
        2,
        "at most",
    ),
    (
        "infinite box side",
        "mesh make box --size inf,1,1 -o t.stl",
        2,
        "--size",
    ),
    (
        "zero torque scale",
        "quality @contacts_bad.json",
        2,
        "torque_scale",
    ),
    (
        "unknown gripper",
        "gripper show hand-of-god",
        2,
        "unknown gripper 'hand-of-god'",
    ),
    (
        "missing URDF",
        "gripper show /nonexistent/hand.urdf",
        2,
        "/nonexistent/hand.urdf",
    ),
    (
        "non-unit quaternion",
        "grasp eval --object @box.stl --gripper robotiq-2f85 --pose @long.json",
        2,
        "orientation: quaternion norm is 3.000000",
    ),
    (
        "position out of range",
        "grasp eval --object @box.stl --gripper robotiq-2f85 --pose @huge.json",
        2,
        "huge.json",
    ),
    (
        "unknown joint",
        "grasp eval --object @box.stl --gripper robotiq-2f85 --pose @joint.json",
        2,
        "joints.elbow",
    ),
    (
        "scene export format",
        "grasp eval --object @box.stl --gripper robotiq-2f85 --pose @unit.json --export x.dae",
        2,
        ".glb or .obj",
    ),
    (
        "antipodal on a hand",
        "plan --object @box.stl --gripper barrett --planner antipodal",
        2,
        "needs a parallel jaw",
    ),
    (
        "unknown contact set",
        "plan --object @box.stl --gripper velvet --contacts tentacle",
        2,
        "no contact set 'tentacle'",
    ),
    (
        "--json without --out",
        "plan --object @box.stl --gripper robotiq-2f85 --json",
        2,
        "needs --out",
    ),
    (
        "negative friction",
        "plan --object @box.stl --gripper robotiq-2f85 --mu=-1",
        2,
        "--mu",
    ),
    (
        "100,000 threads",
        "plan --object @box.stl --gripper robotiq-2f85 --threads 100000",
        2,
        "--threads",
    ),
    (
        "grasp file of another format",
        "db import @old_format.yaml --db @good.db",
        2,
        "old_format.yaml",
    ),
    ("not a database", "db list --db @junk.db", 2, "junk.db"),
    (
        "a database from the future",
        "db list --db @future.db",
        2,
        "schema version 99",
    ),
    (
        "a negative schema version",
        "db list --db @negative.db",
        2,
        "schema version -3 is not one graspkit ever wrote",
    ),
    (
        "a directory as database",
        "db list --db @",
        2,
        "is a directory",
    ),
    (
        "no such object",
        "db export --db @good.db --object ghost",
        2,
        "no object 'ghost'",
    ),
    (
        "no such grasp",
        "db review --db @good.db --reject 4242",
        2,
        "no grasp with id 4242",
    ),
    (
        "database without a grasps table (was exit 1)",
        "db export --db @broken.db --object box",
        2,
        "table 'grasps' is missing",
    ),
    (
        "database with text where a number belongs (was exit 1)",
        "db export --db @typed.db --object box",
        2,
        "wrong type",
    ),
    (
        "unknown arm",
        "select --db @good.db --object box --object-pose @unit.json --config @select_bad.yaml",
        2,
        "r2d2",
    ),
    (
        "selection pose",
        "select --db @good.db --object box --object-pose @long.json --config @select.yaml",
        2,
        "orientation",
    ),
    (
        "scene box without size",
        "select --db @good.db --object box --object-pose @unit.json --config @select.yaml --scene @scene_bad.yaml",
        2,
        "scene_bad.yaml: error: line 2 column 5: missing field `size`",
    ),
    (
        "a stored pose that is no rotation",
        "select --db @bad_pose.db --object box --object-pose @unit.json --config @select.yaml",
        2,
        "stored pose: orientation",
    ),
    (
        "bad design module",
        "design --object @box.stl --module @module_bad.yaml",
        2,
        "torque_limit",
    ),
    (
        "axis rays with the SA design planner",
        "design --object ketchup --planner sa --axis-rays",
        2,
        "axis rays are approaches of the sampled planner",
    ),
    (
        "record format",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @box.yaml --record x.txt",
        2,
        ".json or .glb",
    ),
    (
        "record id not in the file",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @box.yaml --record @r.json --record-id 77",
        2,
        "--record-id 77",
    ),
    (
        "a mass that overflows the inertia",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @box.yaml --mass 1e308",
        2,
        "mass must be a positive number of kilograms up to",
    ),
    (
        "a zero top",
        "select --db @good.db --object box --object-pose @unit.json --config @select.yaml --top 0",
        2,
        "--top",
    ),
    (
        "pull-in without belts",
        "simulate pull-in --object @box.stl --gripper robotiq-2f85 --pose @unit.json",
        2,
        "belts",
    ),
    (
        "a torsion record with a gap",
        "frog flexure-fit --data @chirp_gap.csv",
        2,
        "chirp_gap.csv:4",
    ),
    (
        "a torsion record with NaN",
        "frog flexure-fit --data @chirp_nan.csv",
        2,
        "chirp_nan.csv:3",
    ),
    (
        "a torsion record that is a device",
        "frog flexure-fit --data /dev/zero",
        2,
        "/dev/zero",
    ),
    (
        "a fit of order 0",
        "frog flexure-fit --data @chirp_gap.csv --order 0",
        2,
        "--order",
    ),
    (
        "a chirp of 10^12 samples",
        "frog flexure-data -o @big.csv --dt 1e-9",
        2,
        "4,000,000 samples",
    ),
    (
        "FROG's grasp on a jaw without a cable",
        "frog grasp --object @box.stl --gripper robotiq-2f85",
        2,
        "no tendon",
    ),
    (
        "a calibration file that is a pose",
        "frog grasp --object @box.stl --mode soft --calibration @unit.json",
        2,
        "unit.json",
    ),
    (
        "a calibration of no trials",
        "frog calibrate --trials 0",
        2,
        "--trials",
    ),
    (
        "a FROG run recorded as text",
        "frog grasp --object @box.stl --record run.txt",
        2,
        ".json or .glb",
    ),
    (
        "a FROG grasp at a NaN depth",
        "frog grasp --object @box.stl --depth NaN",
        2,
        "--depth",
    ),
    (
        "a FROG tension above its motor's",
        "frog grasp --object @box.stl --max-tension 50",
        2,
        "motor limit of 10 N",
    ),
    (
        "a soft FROG grasp with an epsilon above the motor's limit",
        "frog grasp --object @box.stl --mode soft --epsilon 1e300",
        2,
        "below frog's motor limit",
    ),
    (
        "a FROG pull plotted as PNG",
        "frog pull --object @box.stl --plot pull.png",
        2,
        "name it .svg",
    ),
    (
        "a FROG pull longer than allowed",
        "frog pull --object @box.stl --speed 1e-6",
        2,
        "takes longer than",
    ),
    (
        "a FROG pull at no speed",
        "frog pull --object @box.stl --speed 0",
        2,
        "--speed",
    ),
    (
        "a FROG pull on a jaw without a cable",
        "frog pull --object @box.stl --gripper robotiq-2f85 --mode hard",
        2,
        "no tendon",
    ),
    (
        "a flexure model file that is a pose",
        "frog grasp --object @box.stl --flexure-model @unit.json",
        2,
        "not a flexure model",
    ),
    (
        "a FROG grasp held for a week",
        "frog grasp --object @box.stl --hold 604800",
        2,
        "hold within",
    ),
    (
        "a FROG grasp with the palm inside the object",
        "frog grasp --object @box.stl --depth 0",
        2,
        "overlaps the object",
    ),
    (
        "grasp modes for a gripper without belts",
        "inhand modes --object @box.stl --gripper robotiq-2f85",
        2,
        "belts",
    ),
    (
        "grasp modes with an endless plan budget",
        "inhand modes --object @box.stl --plan-time 1e308",
        2,
        "plan time",
    ),
    ("unknown command", "frobnicate", 2, "frobnicate"),
];

#[test]
fn every_failure_maps_to_its_exit_code_and_names_the_place() {
    let f = Fixture::new();
    assert!(CASES.len() >= 20);
    let mut wrong = Vec::new();
    for &(what, args, code, message) in CASES {
        let args: Vec<String> = args
            .split_whitespace()
            .map(|a| match a.strip_prefix('@') {
                Some(name) => f.s(name),
                None => a.to_string(),
            })
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = graspkit(&args);
        let err = stderr(&out);
        let ok =
            out.status.code() == Some(code) && err.contains(message) && !err.contains("panicked");
        if !ok {
            let got = out.status.code();
            let err = err.trim();
            wrong.push(format!(
                "{what}: exit {got:?}, expected {code} with '{message}'; {err}"
            ));
        }
    }
    let n = wrong.len();
    assert!(
        wrong.is_empty(),
        "{n} of {} cases wrong:\n{}",
        CASES.len(),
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
