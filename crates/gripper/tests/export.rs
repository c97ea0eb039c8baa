//! Export every built-in gripper as URDF + sidecar + meshes and load it back.

use graspkit_gripper::urdf::load_gripper_files;
use graspkit_gripper::*;

#[test]
fn every_builtin_round_trips_through_urdf_and_sidecar() {
    let root = std::env::temp_dir().join(format!("graspkit-export-{}", std::process::id()));
    for name in builtin::NAMES {
        let g = builtin::builtin(name).unwrap();
        let dir = root.join(name);
        let urdf = export::export_gripper(&g, &dir).unwrap();
        let back = load_gripper_files(&urdf, &urdf.with_extension("yaml"), &[])
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(back.name(), g.name());
        assert_eq!(back.links().len(), g.links().len(), "{name}");
        assert_eq!(back.joints().len(), g.joints().len(), "{name}");
        assert_eq!(
            back.active_surfaces().len(),
            g.active_surfaces().len(),
            "{name}"
        );
        assert_eq!(
            back.contact_sets()
                .iter()
                .map(|s| s.contacts.len())
                .sum::<usize>(),
            g.contact_sets()
                .iter()
                .map(|s| s.contacts.len())
                .sum::<usize>()
        );
        assert!((back.X_EG().translation - g.X_EG().translation).length() < 1e-12);
        // Efforts and springs survive, joint by joint.
        for j in g.joints() {
            let b = back.joints().iter().find(|b| b.name == j.name).unwrap();
            assert_eq!(b.effort, j.effort, "{name} {}", j.name);
            assert_eq!(b.spring, j.spring, "{name} {}", j.name);
        }
        // Same kinematics at a bent posture (joints matched by name: the order may differ).
        let amplitudes = vec![0.3; g.eigengrasps().basis.len()];
        let q = g.posture(&amplitudes);
        let q_back: Vec<f64> = back
            .joints()
            .iter()
            .map(|j| q[g.joint_index(&j.name).unwrap()])
            .collect();
        let a = kinematics::link_poses(&g, &q);
        let b = kinematics::link_poses(&back, &q_back);
        for (l, link) in g.links().iter().enumerate() {
            let lb = back.link_index(&link.name).unwrap();
            assert!(
                (a[l].translation - b[lb].translation).length() < 1e-9,
                "{name}: {}",
                link.name
            );
            assert!(
                a[l].rotation.dot(b[lb].rotation).abs() > 1.0 - 1e-12,
                "{name}: {}",
                link.name
            );
            assert_eq!(back.links()[lb].collision.len(), link.collision.len());
        }
        for (j, joint) in g.joints().iter().enumerate() {
            let jb = &back.joints()[back.joint_index(&joint.name).unwrap()];
            assert_eq!(
                (jb.kind, jb.lower, jb.upper, jb.keeps_closing),
                (joint.kind, joint.lower, joint.upper, joint.keeps_closing)
            );
            assert_eq!(
                jb.mimic.map(|m| back.joints()[m.joint].name.clone()),
                joint.mimic.map(|m| g.joints()[m.joint].name.clone()),
                "{name} joint {j}"
            );
        }
    }
    std::fs::remove_dir_all(&root).unwrap();
}

/// Regression: names were pasted into the URDF unescaped, so a link called `a&b` or
/// `<tip>` wrote a file no XML reader accepts.
#[test]
fn names_that_xml_must_escape_survive_the_round_trip() {
    let jaw = builtin::builtin("robotiq-2f85").unwrap();
    let mut links = jaw.links().to_vec();
    links[1].name = "left<finger>&co".into();
    let mut joints = jaw.joints().to_vec();
    joints[0].name = "j'1&2".into();
    let g = Gripper::new(
        "test",
        "jaw \"A&B\"",
        links,
        joints,
        jaw.X_EG(),
        jaw.eigengrasps().clone(),
        jaw.contact_sets().to_vec(),
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("graspkit-export-xml-{}", std::process::id()));
    let urdf = export::export_gripper(&g, &dir).unwrap();
    let text = std::fs::read_to_string(&urdf).unwrap();
    assert!(text.contains("left&lt;finger&gt;&amp;co"), "{text}");
    let back = load_gripper_files(&urdf, &urdf.with_extension("yaml"), &[]).unwrap();
    assert_eq!(back.name(), g.name());
    assert!(back.links().iter().any(|l| l.name == "left<finger>&co"));
    assert!(back.joints().iter().any(|j| j.name == "j'1&2"));
}

#[test]
fn the_closing_mode_survives_export_and_a_bad_one_is_refused_by_name() {
    let dir = std::env::temp_dir().join(format!("graspkit-closing-{}", std::process::id()));
    let g = builtin::builtin("robotiq-2f85")
        .unwrap()
        .with_closing_mode(ClosingMode::OnSupport);
    let urdf = export::export_gripper(&g, &dir).unwrap();
    let sidecar = urdf.with_extension("yaml");
    let text = std::fs::read_to_string(&sidecar).unwrap();
    assert!(text.contains("closing_mode: on_support"), "{text}");
    let back = load_gripper_files(&urdf, &sidecar, &[]).unwrap();
    assert_eq!(back.closing_mode(), ClosingMode::OnSupport);
    // The default is not written, and reads back as free.
    let plain = export::export_gripper(&builtin::builtin("robotiq-2f85").unwrap(), &dir).unwrap();
    let text = std::fs::read_to_string(plain.with_extension("yaml")).unwrap();
    assert!(!text.contains("closing_mode"));
    std::fs::write(&sidecar, format!("{text}closing_mode: on_table\n")).unwrap();
    let Err(e) = load_gripper_files(&urdf, &sidecar, &[]) else {
        panic!("on_table was accepted");
    };
    let e = e.to_string();
    assert!(e.contains("closing_mode") || e.contains("on_table"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
