//! The hostile-input suite (issue 13): every command fed malformed, truncated, huge,
//! deeply nested, NaN/inf/1e308, device, FIFO, looping and corrupt inputs. Each case must
//! exit 2 with a message naming the file, field or flag, never print "panicked", finish
//! within 10 s and stay under 1 GiB of data (run under `prlimit --data`).

mod common;
#[path = "hostile/fixtures.rs"]
mod fixtures;

use fixtures::Files;
use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest a case may run.
const TIME_LIMIT: Duration = Duration::from_secs(10);
/// Most memory a case may map for data (heap and anonymous mappings), bytes.
const MEMORY_LIMIT: u64 = 1 << 30;

/// One case: what it is, the command line (`@name` is a fixture file), and a piece of the
/// message that must appear (the file, field or flag, and the problem).
struct Case {
    what: String,
    args: String,
    message: String,
}

fn case(what: &str, args: &str, message: &str) -> Case {
    Case {
        what: what.to_string(),
        args: args.to_string(),
        message: message.to_string(),
    }
}

/// Bad meshes and what their message says besides the file name.
const MESHES: &[(&str, &str)] = &[
    ("empty.stl", "empty"),
    ("noise.stl", ""),
    ("noise.ply", ""),
    ("truncated.stl", ""),
    ("count_max.stl", ""),
    ("nan.stl", ""),
    ("far.stl", ""),
    ("unterminated.stl", ""),
    ("inf.obj", ""),
    ("bad_index.obj", ""),
    ("neg_index.obj", ""),
    ("zero_index.obj", ""),
    ("no_faces.obj", ""),
    ("flat.obj", ""),
    ("long_line.obj", ""),
    ("not_utf8.obj", ""),
    ("huge_header.ply", ""),
    ("bad_header.ply", ""),
    ("truncated.ply", ""),
    ("unknown.xyz", "unknown mesh format"),
    ("dir.stl", "folder"),
    ("fifo.stl", "FIFO"),
    ("loop_a.stl", ""),
    ("missing.stl", ""),
    ("big.stl", "limit of 134217728 bytes"),
];

/// Every command that reads an object mesh, with `{}` for the mesh.
const MESH_COMMANDS: &[&str] = &[
    "mesh info {}",
    "plan --object {} --gripper robotiq-2f85 --grasps 2 --quiet",
    "grasp eval --object {} --gripper robotiq-2f85 --pose @pose.json",
    "simulate lift --object {} --gripper robotiq-2f85 --grasps @box.yaml",
];

const POSES: &[(&str, &str)] = &[
    ("empty.json", "EOF"),
    ("truncated.json", "EOF"),
    ("deep.json", "expected f64"),
    ("nan_literal.json", ""),
    ("far_pose.json", "within 1000 m"),
    ("inf_pose.json", "out of range"),
    ("zero_quat.json", "quaternion"),
    ("string_number.json", "expected f64"),
    ("misspelt.json", "positon"),
    ("array.json", ""),
    ("not_utf8.json", "UTF-8"),
    ("dir.json", "folder"),
    ("fifo.json", "FIFO"),
    ("missing.json", ""),
];

const POSE_COMMANDS: &[&str] = &[
    "grasp eval --object @box.stl --gripper robotiq-2f85 --pose {}",
    "select --db @good.db --object box --config @select.yaml --object-pose {}",
    "select --db @good.db --object box --config @select.yaml --object-pose @pose.json --reference-pose {}",
    "simulate pull-in --object @box.stl --gripper velvet --pose {}",
];

const GRASP_FILES: &[(&str, &str)] = &[
    ("gf_empty.yaml", ""),
    ("gf_format.yaml", "graspkit.grasps/9"),
    ("gf_extra.yaml", "extra_field"),
    ("gf_nan.yaml", ""),
    ("gf_far.yaml", "within 1000 m"),
    ("gf_far_com.yaml", "object.center_of_mass"),
    ("gf_laughs.yaml", ""),
    ("gf_deep.yaml", ""),
    ("gf_deep.json", ""),
    ("gf_tabs.yaml", ""),
    ("gf_not_utf8.yaml", "UTF-8"),
    ("gf_fifo.yaml", "FIFO"),
    ("dir.yaml", "folder"),
    ("missing.yaml", ""),
];

const GRASP_FILE_COMMANDS: &[&str] = &[
    "db import {} --db @scratch.db",
    "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps {}",
];

/// Databases no command can use, and those whose grasps are damaged.
const DATABASES: &[(&str, &str)] = &[
    ("junk.db", ""),
    ("noise.db", ""),
    ("truncated.db", ""),
    ("negative.db", "schema version -3"),
    ("future.db", "newer"),
    ("no_grasps.db", "table 'grasps' is missing"),
    ("no_column.db", "no column 'seed'"),
    (
        "retyped.db",
        "column 'grasps.px' is declared TEXT, not REAL",
    ),
    ("dir.db", "directory"),
    ("fifo.db", "FIFO"),
];
const DAMAGED_GRASPS: &[(&str, &str)] = &[
    ("typed.db", "wrong type"),
    ("bad_json.db", "joints"),
    ("bad_quat.db", "quaternion"),
    ("far.db", "within 1000 m"),
    ("nan.db", ""),
];

const DB_COMMANDS: &[&str] = &[
    "db check --db {}",
    "db list --db {}",
    "db export --db {} --object box",
    "select --db {} --object box --object-pose @pose.json --config @select.yaml",
    "serve --db {} --config @select.yaml --listen 127.0.0.1:0",
];
const GRASP_DB_COMMANDS: &[&str] = &[
    "db check --db {}",
    "db export --db {} --object box",
    "select --db {} --object box --object-pose @pose.json --config @select.yaml",
];

const URDFS: &[(&str, &str)] = &[
    ("deep.urdf", "nested more than 64 deep"),
    ("not_xml.urdf", ""),
    ("no_robot.urdf", ""),
    ("missing_link.urdf", "no_such_link"),
    ("nan_origin.urdf", ""),
    ("far_origin.urdf", ""),
    ("mesh_device.urdf", "/dev/zero"),
    ("mesh_fifo.urdf", "FIFO"),
    ("mesh_missing.urdf", "no_such_mesh.stl"),
    ("zero_box.urdf", ""),
    ("many_links.urdf", "links"),
];

const URDF_COMMANDS: &[&str] = &[
    "gripper show {}",
    "grasp eval --object @box.stl --pose @pose.json --gripper {}",
];

const SIDECARS: &[(&str, &str)] = &[
    ("sc_extra.yaml", "surprise"),
    ("sc_laughs.yaml", ""),
    ("sc_deep.yaml", ""),
    ("sc_far.yaml", "grasp_frame.position"),
    ("sc_joint.yaml", "left_fniger_joint"),
    ("fifo.json", "FIFO"),
    ("dir.yaml", "folder"),
];

const CONFIGS: &[(&str, &str)] = &[
    ("cfg_extra.yaml", "surprise"),
    ("cfg_robot.yaml", "r2d2"),
    ("cfg_laughs.yaml", ""),
    ("cfg_deep.yaml", ""),
    ("cfg_empty.yaml", ""),
    ("cfg_types.yaml", "heuristics"),
    ("cfg_fifo.yaml", "FIFO"),
];

/// Launch files of `plan --config` and a piece of their message besides the file name.
const PLAN_CONFIGS: &[(&str, &str)] = &[
    ("pc_key.yaml", "planner.annealing.t00"),
    ("pc_top.yaml", "budgett"),
    ("pc_nan.yaml", "t0"),
    ("pc_steps.yaml", "steps"),
    ("pc_many.yaml", "steps"),
    ("pc_scale.yaml", "scale"),
    ("pc_eps.yaml", "min_epsilon"),
    ("pc_samples.yaml", "samples_per_restart"),
    ("pc_grasps.yaml", "lots"),
    ("pc_list.yaml", "mapping"),
    ("pc_laughs.yaml", ""),
    ("pc_deep.yaml", ""),
    ("pc_fifo.yaml", "FIFO"),
];

const CONFIG_COMMANDS: &[&str] = &[
    "select --db @good.db --object box --object-pose @pose.json --config {}",
    "serve --db @good.db --listen 127.0.0.1:0 --config {}",
];

const SCENES: &[(&str, &str)] = &[
    ("sc_type.yaml", "pyramid"),
    ("sc_far_size.yaml", "size.x"),
    ("sc_nan_size.yaml", "non-finite"),
    ("sc_negative.yaml", "radius"),
    ("sc_dev.yaml", "/dev/zero"),
    ("sc_fifo.yaml", "FIFO"),
    ("sc_missing.yaml", "no_such_mesh.stl"),
    ("sc_key.yaml", "colour"),
    ("sc_far_pose.yaml", "within 1000 m"),
    ("sc_scene_laughs.yaml", ""),
    ("sc_scene_deep.yaml", ""),
];

const CONTACTS: &[(&str, &str)] = &[
    ("many_contacts.json", "at most 256"),
    ("far_contact.json", "contacts[0].point"),
    ("zero_normal.json", "contacts[0].normal"),
    ("huge_torque_scale.json", "torque_scale"),
    ("many_edges.json", "edges"),
    ("negative_mu.json", "mu"),
    ("contacts_extra.json", "friction"),
    ("far_com.json", "center_of_mass"),
    ("deep.json", ""),
    ("empty.json", "EOF"),
    ("fifo.json", "FIFO"),
];

/// Flags out of range: the flag must be named.
const FLAGS: &[(&str, &str, &str)] = &[
    (
        "box of 1e308",
        "mesh make box --size 1e308,1,1 -o @out.stl",
        "size",
    ),
    (
        "box of NaN",
        "mesh make box --size nan,1,1 -o @out.stl",
        "size",
    ),
    (
        "box of zero",
        "mesh make box --size 0,1,1 -o @out.stl",
        "size",
    ),
    (
        "sphere of 1e308",
        "mesh make sphere --radius 1e308 -o @out.stl",
        "radius",
    ),
    (
        "10^9 segments",
        "mesh make cylinder --segments 1000000000 -o @out.stl",
        "--segments",
    ),
    ("mu NaN", "quality @far_com.json --mu nan", "mu must be"),
    (
        "10^6 edges",
        "quality @far_com.json --edges 1000000",
        "edges",
    ),
    (
        "zero grasps",
        "plan --object @box.stl --gripper robotiq-2f85 --grasps 0",
        "--grasps",
    ),
    (
        "10^5 threads",
        "plan --object @box.stl --gripper robotiq-2f85 --threads 100000",
        "--threads",
    ),
    (
        "negative time limit",
        "plan --object @box.stl --gripper robotiq-2f85 --time-limit=-1",
        "--time-limit",
    ),
    (
        "force of 1e308",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @box.yaml --force 1e308",
        "force",
    ),
    (
        "mass NaN",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @box.yaml --mass nan",
        "--mass",
    ),
    (
        "zero file limit",
        "mesh info @box.stl --max-file-size 0",
        "--max-file-size",
    ),
    (
        "nonsense file limit",
        "mesh info @box.stl --max-file-size 1Q",
        "--max-file-size",
    ),
    (
        "file over a small limit",
        "mesh info @box.stl --max-file-size 100",
        "limit of 100 bytes",
    ),
    (
        "unknown gripper",
        "plan --object @box.stl --gripper /etc/passwd",
        "unknown gripper",
    ),
    (
        "bad listen address",
        "serve --db @good.db --config @select.yaml --listen 999.1.1.1:80",
        "--listen",
    ),
    (
        "zero time budget",
        "serve --db @good.db --config @select.yaml --time-budget 0",
        "--time-budget",
    ),
    (
        "short token",
        "serve --db @good.db --config @select.yaml --token-file @pose.json",
        "--token-file",
    ),
    (
        "missing mesh folder",
        "serve --db @good.db --config @select.yaml --mesh-dir @no_such_dir",
        "--mesh-dir",
    ),
    (
        "missing gripper URDF",
        "serve --db @good.db --config @select.yaml --gripper-urdf @no_such.urdf",
        "no_such.urdf",
    ),
    (
        "grasp-file joint misspelt",
        "simulate lift --object @box.stl --gripper robotiq-2f85 --grasps @gf_joint.yaml",
        "grasps[0].joints.left_fniger_joint",
    ),
    (
        "module laughs",
        "design --object @box.stl --module @module_laughs.yaml",
        "module_laughs.yaml",
    ),
    (
        "module torque",
        "design --object @box.stl --module @module_bad.yaml",
        "torque_limit",
    ),
    (
        "module 1e308",
        "design --object @box.stl --module @module_far.yaml",
        "length",
    ),
    (
        "a device as a pose",
        "grasp eval --object @box.stl --gripper robotiq-2f85 --pose /dev/zero",
        "/dev/zero",
    ),
    (
        "a device as a mesh",
        "mesh info /dev/zero",
        "character device",
    ),
    (
        "a damaged page",
        "db check --db @damaged_page.db",
        "the integrity check found",
    ),
    (
        "a device as a database",
        "db list --db /dev/zero",
        "character device",
    ),
    (
        "a device as contacts",
        "quality /dev/zero",
        "character device",
    ),
    (
        "a device as a URDF",
        "gripper show /dev/null.urdf",
        "/dev/null.urdf",
    ),
];

fn cases() -> Vec<Case> {
    let mut all = Vec::new();
    let mut matrix = |files: &[(&str, &str)], commands: &[&str]| {
        for (file, detail) in files {
            for cmd in commands {
                let what = format!("{} <- {file}", cmd.split(" {}").next().unwrap());
                let args = cmd.replace("{}", &format!("@{file}"));
                all.push(case(&what, &args, file));
                if !detail.is_empty() {
                    all.last_mut().unwrap().message = format!("{file}|{detail}");
                }
            }
        }
    };
    matrix(MESHES, MESH_COMMANDS);
    matrix(POSES, POSE_COMMANDS);
    matrix(GRASP_FILES, GRASP_FILE_COMMANDS);
    matrix(DATABASES, DB_COMMANDS);
    matrix(DAMAGED_GRASPS, GRASP_DB_COMMANDS);
    matrix(URDFS, URDF_COMMANDS);
    matrix(CONTACTS, &["quality {}"]);
    matrix(CONFIGS, CONFIG_COMMANDS);
    matrix(
        PLAN_CONFIGS,
        &[
            "plan --config {} --quiet",
            "plan --config {} --print-config",
        ],
    );
    matrix(
        SCENES,
        &[
            "select --db @good.db --object box --object-pose @pose.json --config @select.yaml --scene {}",
        ],
    );
    for (file, detail) in SIDECARS {
        all.push(case(
            &format!("gripper show <- sidecar {file}"),
            &format!("gripper show @hand/robotiq-2f85.urdf --sidecar @{file}"),
            &format!("{file}|{detail}"),
        ));
    }
    for (what, args, message) in FLAGS {
        all.push(case(what, args, message));
    }
    all
}

/// Runs one case; `None` if it behaved, else what went wrong.
fn run(f: &Files, c: &Case) -> Option<String> {
    let args: Vec<String> = c
        .args
        .split_whitespace()
        .map(|a| match a.strip_prefix('@') {
            Some(name) => f.s(name),
            None => a.to_string(),
        })
        .collect();
    let mut cmd = Command::new("prlimit");
    cmd.arg(format!("--data={MEMORY_LIMIT}"))
        .arg("--")
        .arg(env!("CARGO_BIN_EXE_graspkit"))
        .args(&args)
        .env("XDG_CACHE_HOME", f.path("cache"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    let start = Instant::now();
    let mut child = cmd.spawn().expect("prlimit runs");
    let mut pipe = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = pipe.read_to_end(&mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let err = reader.join().unwrap();
    let first = err.lines().next().unwrap_or("").to_string();
    let Some(status) = status else {
        return Some(format!("{}: still running after {TIME_LIMIT:?}", c.what));
    };
    let wants: Vec<String> = c
        .message
        .split('|')
        .map(|m| m.replace('@', "").to_string())
        .collect();
    let missing: Vec<&String> = wants.iter().filter(|w| !err.contains(w.as_str())).collect();
    if status.code() != Some(2) || !missing.is_empty() || err.contains("panicked") {
        return Some(format!(
            "{}: exit {:?}, message lacks {missing:?}: {first}",
            c.what,
            status.code()
        ));
    }
    None
}

#[test]
fn every_hostile_input_is_refused_with_exit_2_naming_the_place() {
    if Command::new("prlimit").arg("--version").output().is_err() {
        panic!("prlimit (util-linux) is needed to bound the cases' memory");
    }
    let f = Files::new();
    assert!(fixtures::exists(&f.path("loop_a.stl")));
    let all = cases();
    assert!(all.len() >= 150, "{} cases", all.len());
    let start = Instant::now();
    // Two at a time: the suite's machine has two cores.
    let (left, right) = all.split_at(all.len() / 2);
    let wrong: Vec<String> = std::thread::scope(|s| {
        let a = s.spawn(|| left.iter().filter_map(|c| run(&f, c)).collect::<Vec<_>>());
        let b = s.spawn(|| right.iter().filter_map(|c| run(&f, c)).collect::<Vec<_>>());
        let mut w = a.join().unwrap();
        w.extend(b.join().unwrap());
        w
    });
    eprintln!(
        "{} hostile cases in {:.1} s",
        all.len(),
        start.elapsed().as_secs_f64()
    );
    assert!(
        wrong.is_empty(),
        "{} of {} cases wrong:\n{}",
        wrong.len(),
        all.len(),
        wrong.join("\n")
    );
}
