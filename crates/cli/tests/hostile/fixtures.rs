//! The hostile files of the suite, made once in a fresh folder: malformed, truncated,
//! huge, deeply nested, NaN/inf/1e308, devices, FIFOs, loops and corrupt databases. Each
//! is derived from a good file the CLI wrote itself, so a case fails for one reason.

use super::common::*;
use std::path::{Path, PathBuf};

pub struct Files {
    pub dir: PathBuf,
}

/// Deterministic bytes that are no format at all.
fn noise(n: usize) -> Vec<u8> {
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 24) as u8
        })
        .collect()
}

const POSE_OK: &str =
    r#"{"position": {"x": 0, "y": 0, "z": 0.1}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}"#;

fn binary_stl(count: u32, triangles: usize) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&count.to_le_bytes());
    for _ in 0..triangles {
        b.extend_from_slice(&[0u8; 50]);
    }
    b
}

fn ascii_stl(vertex: &str) -> String {
    format!(
        "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex {vertex}\n  endloop\n endfacet\nendsolid t\n"
    )
}

/// YAML whose aliases expand to 10^9 nodes.
fn billion_laughs() -> String {
    let mut s = String::from("a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
    for i in 1..9 {
        let refs = vec![format!("*a{}", i - 1); 10].join(", ");
        s.push_str(&format!("a{i}: &a{i} [{refs}]\n"));
    }
    s
}

impl Files {
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    pub fn s(&self, name: &str) -> String {
        self.path(name).to_str().unwrap().to_string()
    }

    fn write(&self, name: &str, bytes: impl AsRef<[u8]>) {
        std::fs::write(self.path(name), bytes).unwrap();
    }

    fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.path(name)).unwrap()
    }

    /// `name`: the good file `from` with `old` replaced by `new` (which must occur).
    fn mutate(&self, from: &str, name: &str, old: &str, new: &str) {
        let text = self.read(from);
        assert!(text.contains(old), "{from} has no '{old}'");
        self.write(name, text.replacen(old, new, 1));
    }

    fn fifo(&self, name: &str) {
        let ok = std::process::Command::new("mkfifo")
            .arg(self.path(name))
            .status()
            .unwrap()
            .success();
        assert!(ok, "mkfifo {name}");
    }

    fn db_with(&self, name: &str, sql: &str) {
        std::fs::copy(self.path("good.db"), self.path(name)).unwrap();
        graspkit_database::testing::execute(&self.path(name), sql).unwrap();
    }

    pub fn new() -> Files {
        let dir = tmp_in("hostile", "files");
        std::fs::create_dir_all(&dir).unwrap();
        let f = Files { dir };
        f.good_files();
        f.meshes();
        f.json_files();
        f.grasp_files();
        f.databases();
        f.grippers();
        f.yaml_files();
        f.plan_configs();
        f
    }

    fn good_files(&self) {
        box_grasps_and_db(&self.dir);
        self.write("pose.json", POSE_OK);
        let select = std::fs::read_to_string(examples().join("select.yaml")).unwrap();
        self.write("select.yaml", select);
        std::fs::create_dir_all(self.path("dir.stl")).unwrap();
        std::fs::create_dir_all(self.path("dir.json")).unwrap();
        std::fs::create_dir_all(self.path("dir.db")).unwrap();
        std::fs::create_dir_all(self.path("dir.urdf")).unwrap();
        std::fs::create_dir_all(self.path("dir.yaml")).unwrap();
    }

    fn meshes(&self) {
        self.write("empty.stl", b"");
        self.write("noise.stl", noise(4096));
        self.write("noise.ply", noise(4096));
        self.write("truncated.stl", binary_stl(1_000_000, 2));
        self.write("count_max.stl", binary_stl(u32::MAX, 0));
        self.write("nan.stl", ascii_stl("nan 0 1"));
        self.write("far.stl", ascii_stl("0 1e308 1"));
        self.write(
            "unterminated.stl",
            "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n",
        );
        self.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n");
        self.write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
        self.write("neg_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -5 -6 -7\n");
        self.write("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
        self.write("no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        self.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
        let mut long = String::from("v ");
        long.push_str(&"1 ".repeat(3_000_000));
        long.push_str("\nf 1 2 3\n");
        self.write("long_line.obj", long);
        let mut bad_utf8 = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".to_vec();
        bad_utf8.extend_from_slice(&[0xff, 0xfe, 0x00, 0x80]);
        self.write("not_utf8.obj", bad_utf8);
        self.write("huge_header.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n");
        self.write(
            "bad_header.ply",
            "ply\nformat ascii 1.0\nelement vertex many\nend_header\n",
        );
        let mut ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\nproperty float z\nelement face 10\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
        ply.extend_from_slice(&[0u8; 10]);
        self.write("truncated.ply", ply);
        self.write("unknown.xyz", "these are words, not a mesh\n");
        self.fifo("fifo.stl");
        std::os::unix::fs::symlink(self.path("loop_b.stl"), self.path("loop_a.stl")).unwrap();
        std::os::unix::fs::symlink(self.path("loop_a.stl"), self.path("loop_b.stl")).unwrap();
        // A sparse file over the 128 MiB default read limit: no disk used.
        let big = std::fs::File::create(self.path("big.stl")).unwrap();
        big.set_len(200 << 20).unwrap();
    }

    fn json_files(&self) {
        self.write("empty.json", "");
        self.write("truncated.json", r#"{"position": {"x""#);
        self.write("deep.json", "[".repeat(100_000));
        self.write(
            "nan_literal.json",
            POSE_OK.replace("\"z\": 0.1", "\"z\": NaN"),
        );
        self.write(
            "far_pose.json",
            POSE_OK.replace("\"z\": 0.1", "\"z\": 1e308"),
        );
        self.write(
            "inf_pose.json",
            POSE_OK.replace("\"z\": 0.1", "\"z\": 1e999"),
        );
        self.write("zero_quat.json", POSE_OK.replace("\"w\": 1", "\"w\": 0"));
        self.write(
            "string_number.json",
            POSE_OK.replace("\"z\": 0.1", "\"z\": \"0.1\""),
        );
        self.write("misspelt.json", POSE_OK.replace("position", "positon"));
        self.write("array.json", "[]");
        self.write("not_utf8.json", [b'{', 0xff, 0xfe, b'}']);
        self.fifo("fifo.json");
        // Contacts files.
        let contact =
            r#"{"point": {"x": 0.01, "y": 0, "z": 0}, "normal": {"x": -1, "y": 0, "z": 0}}"#;
        let contacts = |body: &str, extra: &str| {
            format!(
                r#"{{"center_of_mass": {{"x": 0, "y": 0, "z": 0}}, "torque_scale": 10{extra}, "contacts": [{body}]}}"#
            )
        };
        self.write(
            "many_contacts.json",
            contacts(&vec![contact; 100_000].join(","), ""),
        );
        self.write(
            "far_contact.json",
            contacts(&contact.replace("0.01", "1e308"), ""),
        );
        self.write(
            "zero_normal.json",
            contacts(&contact.replace("-1", "0"), ""),
        );
        self.write(
            "huge_torque_scale.json",
            contacts(contact, "").replace("\"torque_scale\": 10", "\"torque_scale\": 1e308"),
        );
        self.write(
            "many_edges.json",
            contacts(contact, r#", "edges": 1000000"#),
        );
        self.write("negative_mu.json", contacts(contact, r#", "mu": -1"#));
        self.write(
            "contacts_extra.json",
            contacts(contact, r#", "friction": 1"#),
        );
        self.write(
            "far_com.json",
            contacts(contact, "").replace(
                r#""center_of_mass": {"x": 0"#,
                r#""center_of_mass": {"x": -1e308"#,
            ),
        );
    }

    fn grasp_files(&self) {
        self.write("gf_empty.yaml", "");
        self.mutate(
            "box.yaml",
            "gf_format.yaml",
            "graspkit.grasps/1",
            "graspkit.grasps/9",
        );
        self.write(
            "gf_extra.yaml",
            format!("{}extra_field: 1\n", self.read("box.yaml")),
        );
        self.mutate(
            "box.yaml",
            "gf_joint.yaml",
            "left_finger_joint",
            "left_fniger_joint",
        );
        self.mutate(
            "box.yaml",
            "gf_nan.yaml",
            "    w: ",
            "    w: .nan\n    ww: ",
        );
        self.mutate(
            "box.yaml",
            "gf_far_com.yaml",
            "center_of_mass:\n    x: 0.0",
            "center_of_mass:\n    x: 1e308",
        );
        let text = self.read("box.yaml");
        let anchor = "    position:\n      x: ";
        let at = text.find(anchor).expect("a grasp position") + anchor.len();
        let end = at + text[at..].find('\n').unwrap();
        self.write(
            "gf_far.yaml",
            format!("{}1e308{}", &text[..at], &text[end..]),
        );
        self.write("gf_laughs.yaml", billion_laughs());
        self.write(
            "gf_deep.yaml",
            format!("{}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.write(
            "gf_deep.json",
            format!("{}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.write(
            "gf_tabs.yaml",
            "format: graspkit.grasps/1\nobject:\n\tname: box\n",
        );
        self.write("gf_not_utf8.yaml", [b'f', 0xff, 0xfe]);
        self.fifo("gf_fifo.yaml");
    }

    fn databases(&self) {
        self.write(
            "junk.db",
            "this is not an SQLite database, it is a text file\n",
        );
        self.write("noise.db", noise(8192));
        let good = std::fs::read(self.path("good.db")).unwrap();
        self.write("truncated.db", &good[..good.len().min(4096)]);
        std::fs::copy(self.path("good.db"), self.path("negative.db")).unwrap();
        graspkit_database::testing::set_user_version(&self.path("negative.db"), -3).unwrap();
        std::fs::copy(self.path("good.db"), self.path("future.db")).unwrap();
        graspkit_database::testing::set_user_version(&self.path("future.db"), 99).unwrap();
        self.db_with("no_grasps.db", "DROP TABLE grasps;");
        self.db_with("no_column.db", "ALTER TABLE grasps DROP COLUMN seed;");
        self.db_with("typed.db", "UPDATE grasps SET px = 'abc';");
        self.db_with(
            "retyped.db",
            "ALTER TABLE grasps RENAME COLUMN px TO px_old; ALTER TABLE grasps ADD COLUMN px TEXT;",
        );
        self.db_with("bad_json.db", "UPDATE grasps SET joints = '{not json';");
        self.db_with("bad_quat.db", "UPDATE grasps SET qw = 5.0;");
        self.db_with("far.db", "UPDATE grasps SET px = 1e308;");
        self.db_with("nan.db", "UPDATE grasps SET py = 'NaN';");
        self.fifo("fifo.db");
        // The page header of the grasps index (page 7: the migrations create the tables
        // in a fixed order) overwritten: only SQLite's integrity check sees it.
        let mut page = good.clone();
        page[4096 * 6 + 8..4096 * 6 + 17].copy_from_slice(&[0, 0, 0, 0, 7, 7, 7, 7, 7]);
        self.write("damaged_page.db", page);
    }

    fn grippers(&self) {
        let out = graspkit(&["gripper", "export", "robotiq-2f85", "-o", &self.s("hand")]);
        assert!(out.status.success(), "{}", stderr(&out));
        std::fs::copy(
            self.path("hand/robotiq-2f85.yaml"),
            self.path("sidecar.yaml"),
        )
        .unwrap();
        let good = "hand/robotiq-2f85.urdf";
        let deep = format!(
            "<robot name=\"r\">{}{}</robot>",
            "<a>".repeat(20_000),
            "</a>".repeat(20_000)
        );
        self.write("deep.urdf", deep);
        self.write("not_xml.urdf", "this is { not xml");
        self.write("no_robot.urdf", "<?xml version=\"1.0\"?><foo/>");
        self.mutate(
            good,
            "missing_link.urdf",
            "<child link=\"left_finger\"/>",
            "<child link=\"no_such_link\"/>",
        );
        self.mutate(
            good,
            "nan_origin.urdf",
            "<origin xyz=\"0 0 0.05\"",
            "<origin xyz=\"0 nan 0.05\"",
        );
        self.mutate(
            good,
            "far_origin.urdf",
            "<origin xyz=\"0 0 0.05\"",
            "<origin xyz=\"0 1e308 0.05\"",
        );
        self.mutate(
            good,
            "mesh_device.urdf",
            "<box size=\"0.075 0.09 0.1\"/>",
            "<mesh filename=\"file:///dev/zero\"/>",
        );
        self.mutate(
            good,
            "mesh_fifo.urdf",
            "<box size=\"0.075 0.09 0.1\"/>",
            &format!("<mesh filename=\"file://{}\"/>", self.s("fifo.stl")),
        );
        self.mutate(
            good,
            "mesh_missing.urdf",
            "<box size=\"0.075 0.09 0.1\"/>",
            "<mesh filename=\"no_such_mesh.stl\"/>",
        );
        self.mutate(
            good,
            "zero_box.urdf",
            "<box size=\"0.075 0.09 0.1\"/>",
            "<box size=\"0 0.09 0.1\"/>",
        );
        let links: String = (0..300).map(|i| format!("<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"fixed\"><parent link=\"base\"/><child link=\"l{i}\"/></joint>")).collect();
        self.mutate(
            good,
            "many_links.urdf",
            "</robot>",
            &format!("{links}</robot>"),
        );
        self.fifo("fifo.urdf");
        self.write(
            "sc_extra.yaml",
            format!("{}surprise: 1\n", self.read("sidecar.yaml")),
        );
        self.write("sc_laughs.yaml", billion_laughs());
        self.write(
            "sc_deep.yaml",
            format!("{}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.mutate("sidecar.yaml", "sc_far.yaml", "z: 0.15", "z: 1e308");
        self.mutate(
            "sidecar.yaml",
            "sc_joint.yaml",
            "closing:\n  left_finger_joint",
            "closing:\n  left_fniger_joint",
        );
        for name in [
            "deep",
            "not_xml",
            "no_robot",
            "missing_link",
            "nan_origin",
            "far_origin",
            "mesh_device",
            "mesh_fifo",
            "mesh_missing",
            "zero_box",
            "many_links",
        ] {
            std::fs::copy(
                self.path("sidecar.yaml"),
                self.path(&format!("{name}.yaml")),
            )
            .unwrap();
        }
    }

    fn yaml_files(&self) {
        let select = self.read("select.yaml");
        self.write("cfg_extra.yaml", format!("{select}surprise: 1\n"));
        self.write(
            "cfg_robot.yaml",
            "robot: {builtin: r2d2}\nheuristics: []\nmode: best\n",
        );
        self.write("cfg_laughs.yaml", billion_laughs());
        self.write(
            "cfg_deep.yaml",
            format!("{}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.write("cfg_empty.yaml", "");
        self.write(
            "cfg_types.yaml",
            "robot: {builtin: panda}\nheuristics: 5\nmode: best\n",
        );
        self.fifo("cfg_fifo.yaml");
        let obj = |body: &str| {
            format!(
                "objects:\n  - {{name: shelf, pose: {{position: {{x: 0.5, y: 0.3, z: 0.1}}, orientation: {{x: 0, y: 0, z: 0, w: 1}}}}, {body}}}\n"
            )
        };
        self.write("sc_type.yaml", obj("type: pyramid"));
        self.write(
            "sc_far_size.yaml",
            obj("type: box, size: {x: 1e308, y: 0.1, z: 0.1}"),
        );
        self.write(
            "sc_nan_size.yaml",
            obj("type: box, size: {x: .nan, y: 0.1, z: 0.1}"),
        );
        self.write(
            "sc_negative.yaml",
            obj("type: cylinder, radius: -0.1, height: 0.2"),
        );
        self.write("sc_dev.yaml", obj("type: mesh, path: /dev/zero"));
        self.write(
            "sc_fifo.yaml",
            obj(&format!("type: mesh, path: {}", self.s("fifo.stl"))),
        );
        self.write("sc_missing.yaml", obj("type: mesh, path: no_such_mesh.stl"));
        self.write(
            "sc_key.yaml",
            obj("type: box, size: {x: 0.1, y: 0.1, z: 0.1}, colour: red"),
        );
        self.write(
            "sc_far_pose.yaml",
            obj("type: box, size: {x: 0.1, y: 0.1, z: 0.1}").replace("x: 0.5", "x: 1e308"),
        );
        self.write("sc_scene_laughs.yaml", billion_laughs());
        self.write(
            "sc_scene_deep.yaml",
            format!("objects: {}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.write("module_laughs.yaml", billion_laughs());
        self.write(
            "module_bad.yaml",
            "length: 0.08\nwidth: 0.05\ntorque_limit: -1\nmass: 0.06\nrange: 1.5\n",
        );
        self.write(
            "module_far.yaml",
            "length: 1e308\nwidth: 0.05\ntorque_limit: 1\nmass: 0.06\nrange: 1.5\n",
        );
    }

    /// Launch files for `plan --config`: each names the box so that only its flaw stops it.
    fn plan_configs(&self) {
        let good = "object: {mesh: box.stl}\ngripper: {name: robotiq-2f85}\n";
        let with = |name: &str, extra: &str| self.write(name, format!("{good}{extra}"));
        with("pc_key.yaml", "planner: {annealing: {t00: 1}}\n");
        with("pc_top.yaml", "budgett: {grasps: 3}\n");
        with(
            "pc_nan.yaml",
            "planner: {name: sa, annealing: {t0: .nan}}\n",
        );
        with(
            "pc_steps.yaml",
            "planner: {name: sa, annealing: {steps: 1e12}}\n",
        );
        with(
            "pc_many.yaml",
            "planner: {name: sa, annealing: {steps: 100000000000}}\n",
        );
        with("pc_scale.yaml", "object: {mesh: box.stl, scale: 1e308}\n");
        with("pc_eps.yaml", "quality: {min_epsilon: -1}\n");
        with(
            "pc_samples.yaml",
            "planner: {antipodal: {samples_per_restart: 0}}\n",
        );
        with("pc_grasps.yaml", "budget: {grasps: lots}\n");
        self.write(
            "pc_dev.yaml",
            "object: {mesh: /dev/zero}\ngripper: {name: robotiq-2f85}\n",
        );
        self.write("pc_list.yaml", "- object\n- gripper\n");
        self.write("pc_laughs.yaml", billion_laughs());
        self.write(
            "pc_deep.yaml",
            format!("object: {}1{}", "[".repeat(10_000), "]".repeat(10_000)),
        );
        self.fifo("pc_fifo.yaml");
    }
}

/// Whether `p` exists (symlink loops count).
pub fn exists(p: &Path) -> bool {
    std::fs::symlink_metadata(p).is_ok()
}
