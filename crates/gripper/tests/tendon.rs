//! Tendons and backstops in the sidecar: read, checked, written back; the route's length
//! and moment arms against a hand-computed case.

use graspkit_gripper::urdf::gripper_from_urdf;
use graspkit_gripper::*;

const URDF: &str = r#"<robot name="t">
<link name="base"/>
<link name="post"/>
<link name="a"/>
<joint name="fix" type="fixed"><parent link="base"/><child link="post"/><origin xyz="0 0.05 0"/></joint>
<joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="1.5" effort="1" velocity="1"/></joint>
</robot>"#;

const SIDECAR: &str = "name: t\ngrasp_frame:\n  position: {x: 0, y: 0, z: 0.1}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\nclosing: {j1: 1.0}\n";

fn load(sidecar: &str) -> Result<Gripper, GripperError> {
    gripper_from_urdf("t.urdf", URDF, "t.yaml", sidecar, &|name| {
        Err(graspkit_geometry::MeshError::invalid(
            name,
            "no meshes here",
        ))
    })
}

/// A cable from a point 0.04 m up link `a` (which turns about x at the origin) to a point
/// on the fixed post 0.05 m along y.
fn tendon_yaml(exit: &str, radius: f64) -> String {
    format!(
        "{SIDECAR}springs:\n  j1: {{stiffness: 0.05, backstop: {{angle: 0.0, stiffness: 2.0}}}}\ntendon:\n  spool_radius: {radius}\n  max_tension: 10\n  friction: {{mu: 0.1, wrap: 1.25}}\n  route:\n  - {{link: a, point: {{x: 0, y: 0, z: 0.04}}}}\n  - {{link: {exit}, point: {{x: 0, y: 0, z: 0}}}}\n"
    )
}

#[test]
fn a_tendon_and_its_backstop_load_and_give_the_geometric_moment_arm() {
    let g = load(&tendon_yaml("post", 0.0115)).unwrap();
    let t = g.tendon().unwrap();
    assert_eq!(t.route.len(), 2);
    assert!((t.closing_efficiency() - (-0.1f64 * 1.25).exp()).abs() < 1e-12);
    let spring = g.joints()[g.joint_index("j1").unwrap()].spring.unwrap();
    assert_eq!(
        spring.backstop,
        Some(Backstop {
            angle: 0.0,
            stiffness: 2.0
        })
    );
    // The guide at (0, -0.04 sin q, 0.04 cos q) after turning q about x; the exit at
    // (0, 0.05, 0): L² = 0.04² + 0.05² + 2·0.04·0.05 sin q, so -dL/dq = -0.002 cos q / L.
    for q in [0.0f64, 0.3, 1.0] {
        let qs = vec![q; g.joints().len()];
        let j = g.joint_index("j1").unwrap();
        let l = (0.04f64.powi(2) + 0.05f64.powi(2) + 2.0 * 0.04 * 0.05 * q.sin()).sqrt();
        assert!((t.length(&g, &qs) - l).abs() < 1e-12);
        let arm = t.moment_arms(&g, &qs)[j];
        assert!((arm - (-0.002 * q.cos() / l)).abs() < 1e-8, "{q}: {arm}");
    }
}

#[test]
fn an_exported_tendon_hand_reads_back_the_same() {
    let g = builtin::builtin("frog").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let urdf = export::export_gripper(&g, dir.path()).unwrap();
    let back = urdf::load_gripper_files(&urdf, &urdf.with_extension("yaml"), &[]).unwrap();
    assert_eq!(back.tendon(), g.tendon());
    let springs = |g: &Gripper| g.joints().iter().map(|j| j.spring).collect::<Vec<_>>();
    assert_eq!(springs(&back), springs(&g));
    assert_eq!(g.tendon().unwrap().route.len(), 7);
    assert!(springs(&g).iter().flatten().all(|s| s.backstop.is_some()));
}

#[test]
fn bad_tendons_and_backstops_are_refused_with_their_place() {
    for (sidecar, place) in [
        (tendon_yaml("nowhere", 0.0115), "tendon.route[1].link"),
        (tendon_yaml("a", 0.0115), "tendon"),
        (tendon_yaml("post", -1.0), "tendon"),
        (tendon_yaml("post", f64::NAN), "tendon"),
        (
            tendon_yaml("post", 0.01).replace("stiffness: 2.0", "stiffness: -2.0"),
            "spring backstop",
        ),
        (
            tendon_yaml("post", 0.01).replace("stiffness: 0.05", "stiffness: .nan"),
            "spring stiffness",
        ),
        (
            tendon_yaml("post", 0.01).replace("  - {link: post", "  - {lnk: post"),
            "YAML",
        ),
    ] {
        let e = load(&sidecar)
            .err()
            .unwrap_or_else(|| panic!("accepted: {sidecar}"));
        assert!(e.to_string().contains(place), "{place}: {e}");
    }
}
