//! Grippers from URDF + sidecar: the built-in Franka hand, and malformed descriptions.

use graspkit_geometry::shapes;
use graspkit_gripper::urdf::{gripper_from_urdf, load_gripper_files};
use graspkit_gripper::*;
use graspkit_spatial::Vec3;

#[test]
fn panda_hand_loads_from_its_urdf_with_its_coupled_fingers() {
    let g = builtin::builtin("panda-hand").unwrap();
    assert_eq!(g.links().len(), 4); // hand, two fingers, grasp target
    let j2 = g.joint_index("panda_finger_joint2").unwrap();
    assert_eq!(
        g.joints()[j2].mimic.unwrap().joint,
        g.joint_index("panda_finger_joint1").unwrap()
    );
    assert_eq!((g.joints()[j2].lower, g.joints()[j2].upper), (0.0, 0.04));
}

const SIDECAR: &str = "name: test\ngrasp_frame:\n  position: {x: 0, y: 0, z: 0.1}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\nclosing: {j1: -1.0}\n";

fn urdf(joints: &str, links: &str) -> String {
    format!("<robot name=\"t\">\n<link name=\"base\"/>\n{links}\n{joints}\n</robot>")
}

fn load(urdf_text: &str, sidecar: &str) -> Result<Gripper, GripperError> {
    gripper_from_urdf("t.urdf", urdf_text, "t.yaml", sidecar, &|name| {
        Err(graspkit_geometry::MeshError::invalid(
            name,
            "mesh not found",
        ))
    })
}

const J1: &str = "<joint name=\"j1\" type=\"prismatic\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/></joint>";

#[test]
fn a_missing_link_mesh_is_the_error_s_cause() {
    let links = "<link name=\"a\"><collision><geometry><mesh filename=\"pad.stl\"/></geometry></collision></link>";
    let e = load(&urdf(J1, links), SIDECAR).err().unwrap();
    assert_eq!(
        e.to_string(),
        "t.urdf: link 'a', collision 0: pad.stl: mesh not found"
    );
    let cause = std::error::Error::source(&e).expect("the mesh error is kept");
    assert_eq!(cause.to_string(), "pad.stl: mesh not found");
}

#[test]
fn sidecar_belts_load() {
    let side = format!(
        "{SIDECAR}active_surfaces:\n  belt: {{link: a, center: {{x: 0, y: 0, z: 0.02}}, normal: {{x: 0, y: -1, z: 0}}, drive: {{x: 0, y: 0, z: -1}}, length: 0.05, width: 0.02}}\n"
    );
    let g = load(&urdf(J1, "<link name=\"a\"/>"), &side).unwrap();
    assert_eq!(g.active_surfaces().len(), 1);
    assert_eq!(g.active_surfaces()[0].link, g.link_index("a").unwrap());
}

#[test]
fn a_minimal_urdf_loads() {
    let g = load(&urdf(J1, "<link name=\"a\"><collision><geometry><box size=\"0.02 0.01 0.04\"/></geometry></collision></link>"), SIDECAR).unwrap();
    assert_eq!(g.joints()[0].closing_velocity, -1.0);
    assert_eq!(g.joints()[0].effort, Some(1.0));
    assert_eq!(g.joints()[0].spring, None);
    let sprung = load(
        &urdf(J1, "<link name=\"a\"/>"),
        &format!("{SIDECAR}springs: {{j1: {{stiffness: 20.5, rest: 0.01}}}}\n"),
    )
    .unwrap();
    assert_eq!(
        sprung.joints()[0].spring,
        Some(JointSpring {
            stiffness: 20.5,
            rest: 0.01,
            backstop: None,
        })
    );
    assert!((g.X_EG().translation.z - 0.1).abs() < 1e-15);
}

#[test]
fn malformed_descriptions_name_the_file_and_element() {
    let a = "<link name=\"a\"/>";
    let cases: Vec<(String, String, &str)> = vec![
        (
            urdf(
                J1,
                "<link name=\"a\"><collision><geometry><mesh filename=\"missing.stl\"/></geometry></collision></link>",
            ),
            SIDECAR.into(),
            "missing.stl: mesh not found",
        ),
        (
            urdf(&J1.replace("prismatic", "floating"), a),
            SIDECAR.into(),
            "unsupported joint type",
        ),
        (
            urdf(&J1.replace("upper=\"0.04\"", "upper=\"NaN\""), a),
            SIDECAR.into(),
            "finite",
        ),
        (
            urdf(&J1.replace("lower=\"0\"", "lower=\"1\""), a),
            SIDECAR.into(),
            "inverted limits",
        ),
        (
            urdf(
                &format!(
                    "{J1}<joint name=\"j2\" type=\"prismatic\"><parent link=\"base\"/><child link=\"b\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"nowhere\"/></joint>"
                ),
                "<link name=\"a\"/><link name=\"b\"/>",
            ),
            SIDECAR.into(),
            "mimic refers to joint 'nowhere'",
        ),
        (
            urdf(
                &format!(
                    "{J1}<joint name=\"back\" type=\"fixed\"><parent link=\"a\"/><child link=\"base\"/></joint>"
                ),
                a,
            ),
            SIDECAR.into(),
            "cycle",
        ),
        (
            urdf(J1, a),
            format!(
                "{SIDECAR}contact_sets:\n  pinch:\n    - {{link: ghost, point: {{x: 0, y: 0, z: 0}}, normal: {{x: 0, y: 1, z: 0}}}}\n"
            ),
            "contact_sets.pinch[0].link",
        ),
        (
            urdf(J1, a),
            SIDECAR.replace("j1: -1.0", "elbow: 1.0"),
            "closing.elbow",
        ),
        (
            urdf(J1, a),
            SIDECAR.replace("w: 1", "w: 3"),
            "grasp_frame.orientation",
        ),
        (
            urdf(J1, a),
            format!("{SIDECAR}keeps_closing: [j1]\n"),
            "only a mimic joint",
        ),
        (
            urdf(J1, a),
            format!(
                "{SIDECAR}active_surfaces:\n  belt: {{link: a, center: {{x: 0, y: 0, z: 0}}, normal: {{x: 0, y: 1, z: 0}}, drive: {{x: 0, y: 1, z: 0}}, length: 0.05, width: 0.02}}\n"
            ),
            "orthogonal",
        ),
        (
            urdf(J1, a),
            format!(
                "{SIDECAR}active_surfaces:\n  belt: {{link: ghost, center: {{x: 0, y: 0, z: 0}}, normal: {{x: 0, y: 1, z: 0}}, drive: {{x: 0, y: 0, z: 1}}, length: 0.05, width: 0.02}}\n"
            ),
            "active_surfaces.belt.link",
        ),
        (
            urdf(&J1.replace("effort=\"1\"", "effort=\"NaN\""), a),
            SIDECAR.into(),
            "limit effort",
        ),
        (
            urdf(J1, a),
            format!("{SIDECAR}springs: {{ghost: {{stiffness: 1}}}}\n"),
            "springs.ghost",
        ),
        (
            urdf(J1, a),
            format!("{SIDECAR}springs: {{j1: {{stiffness: -1}}}}\n"),
            "spring stiffness",
        ),
        (urdf(J1, a), "name: [unclosed".into(), "t.yaml"),
        (
            "<robot name=\"t\"><link name=\"base\"".into(),
            SIDECAR.into(),
            "t.urdf",
        ),
    ];
    for (u, s, what) in cases {
        let e = load(&u, &s)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_else(|| panic!("expected an error about {what}"));
        assert!(e.contains(what), "expected '{what}' in: {e}");
        assert!(e.starts_with("t.urdf") || e.starts_with("t.yaml"), "{e}");
    }
}

fn chain(n: usize) -> String {
    let mut links = String::new();
    let mut joints = String::new();
    for i in 0..n {
        let parent = if i == 0 {
            "base".to_string()
        } else {
            format!("l{}", i - 1)
        };
        links.push_str(&format!("<link name=\"l{i}\"/>"));
        joints.push_str(&format!("<joint name=\"j{i}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"l{i}\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"));
    }
    urdf(&joints, &links)
}

#[test]
fn long_chains_load_and_a_thousand_links_are_refused() {
    let side = SIDECAR.replace("j1: -1.0", "j0: 1.0");
    let g = load(&chain(200), &side).unwrap();
    assert_eq!(g.links().len(), 201);
    let poses = kinematics::link_poses(&g, &vec![0.0; 200]);
    assert!((poses[200].translation.z - 2.0).abs() < 1e-9);
    let e = load(&chain(1000), &side).err().unwrap().to_string();
    assert!(
        e.starts_with("t.urdf") && e.contains("1001 links") && e.contains("limited to 256"),
        "{e}"
    );
}

#[test]
fn files_on_disk_resolve_relative_and_package_paths() {
    let dir = std::env::temp_dir().join(format!("graspkit-urdf-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("meshes")).unwrap();
    graspkit_geometry::write_mesh(
        &shapes::cuboid(Vec3::splat(0.02)),
        dir.join("meshes/pad.stl"),
    )
    .unwrap();
    let link = |uri: &str| {
        format!(
            "<link name=\"a\"><collision><geometry><mesh filename=\"{uri}\"/></geometry></collision></link>"
        )
    };
    for uri in ["meshes/pad.stl", "package://my_gripper/meshes/pad.stl"] {
        std::fs::write(dir.join("g.urdf"), urdf(J1, &link(uri))).unwrap();
        std::fs::write(dir.join("g.yaml"), SIDECAR).unwrap();
        let g = load_gripper_files(&dir.join("g.urdf"), &dir.join("g.yaml"), &[]).unwrap();
        assert_eq!(g.links()[1].collision.len(), 1, "{uri}");
    }
    let e = load_gripper_files(&dir.join("nope.urdf"), &dir.join("g.yaml"), &[])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("nope.urdf"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Regression: the sidecar's contact sets were sorted by name, so the default (first) set
/// was the alphabetically first rather than the one written first; and the URDF's links
/// were re-ordered breadth first.
#[test]
fn the_file_s_order_of_sets_links_and_joints_is_kept() {
    let side = format!(
        "{SIDECAR}contact_sets:\n  zeta:\n    - {{link: a, point: {{x: 0, y: 0, z: 0.01}}, normal: {{x: 0, y: -1, z: 0}}}}\n  alpha:\n    - {{link: b, point: {{x: 0, y: 0, z: 0.01}}, normal: {{x: 0, y: 1, z: 0}}}}\n"
    );
    // Depth first in the file: base → a → c, then base → b (breadth first would be a, b, c).
    let joints = format!(
        "{J1}\n<joint name=\"j3\" type=\"revolute\"><parent link=\"a\"/><child link=\"c\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n<joint name=\"j2\" type=\"prismatic\"><parent link=\"base\"/><child link=\"b\"/><axis xyz=\"0 -1 0\"/><limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/></joint>"
    );
    let links = "<link name=\"a\"/><link name=\"c\"/><link name=\"b\"/>";
    let g = load(&urdf(&joints, links), &side).unwrap();
    let sets: Vec<&str> = g.contact_sets().iter().map(|s| s.name.as_str()).collect();
    assert_eq!(sets, ["zeta", "alpha"]);
    // Joints are then sorted parent-first by the model (the root's joints first), in the
    // file's order within a level.
    let names: Vec<&str> = g.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["j1", "j2", "j3"]);
    let links: Vec<&str> = g.links().iter().map(|l| l.name.as_str()).collect();
    assert_eq!(links, ["base", "a", "c", "b"]);
}
