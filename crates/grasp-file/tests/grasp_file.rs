//! Reading, writing and validating grasp files.

use graspkit_grasp_file::*;
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};
use proptest::prelude::*;
use std::collections::BTreeMap;

fn sample(n: usize) -> GraspFile {
    GraspFile {
        format: FORMAT.into(),
        object: ObjectInfo {
            name: "mustard".into(),
            mesh: "objects/mustard.stl".into(),
            scale: 1.0,
            center_of_mass: Xyz {
                x: 0.0,
                y: 0.001,
                z: 0.09,
            },
        },
        gripper: GripperInfo {
            name: "robotiq-2f85".into(),
        },
        quality_model: Some(QualityModelRecord {
            mu: 0.5,
            edges: 8,
            rho: 0.12,
        }),
        grasps: (0..n)
            .map(|i| GraspRecord {
                id: i as u64,
                pose: PoseJson {
                    position: Xyz {
                        x: 0.01 * i as f64,
                        y: -0.2,
                        z: 0.1 / 3.0,
                    },
                    orientation: QuatXyzw {
                        x: 0.0,
                        y: 0.0,
                        z: (0.1f64).sin(),
                        w: (0.1f64).cos(),
                    },
                },
                joints: BTreeMap::from([("finger_joint".to_string(), 0.42)]),
                width: Some(0.043),
                pregrasp_width: Some(0.085),
                pregrasp_joints: (i % 3 == 0).then(|| BTreeMap::from([("j".to_string(), 0.3)])),
                quality: QualityRecord {
                    epsilon: 0.12 / (i + 1) as f64,
                    volume: 0.003,
                    force_closure: true,
                },
                energy: if i % 2 == 0 { Some(1.7) } else { None },
                contacts: vec![ContactRecord {
                    link: "left_pad".into(),
                    point: Xyz {
                        x: 0.0,
                        y: 0.02,
                        z: 0.1,
                    },
                    normal: Xyz {
                        x: 0.0,
                        y: 1.0,
                        z: 0.0,
                    },
                }],
                planner: PlannerRecord {
                    name: "sa".into(),
                    seed: 7,
                    restart: i as u64,
                },
                lift: None,
            })
            .collect(),
    }
}

#[test]
fn yaml_and_json_round_trip_exactly() {
    let f = sample(3);
    for syntax in [Syntax::Yaml, Syntax::Json] {
        let text = f.to_text(syntax);
        let back = GraspFile::parse("g", &text).unwrap();
        assert_eq!(back, f, "{syntax:?}:\n{text}");
    }
}

#[test]
fn the_issue_example_parses() {
    let text = r#"
format: graspkit.grasps/1
object: {name: mustard, mesh: path/to/mesh.stl, scale: 1.0, center_of_mass: {x: 0, y: 0, z: 0}}
gripper: {name: robotiq-2f85}
grasps:
  - id: 0
    pose: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}   # X_OG
    joints: {finger_joint: 0.42}
    width: 0.043            # parallel jaws: opening at contact (m)
    pregrasp_width: 0.085   # opening before closing (m)
    quality: {epsilon: 0.12, volume: 0.003, force_closure: true}
    energy: 1.7
    contacts: [{link: left_pad, point: {x: 0, y: 0, z: 0}, normal: {x: 0, y: 1, z: 0}}]
    planner: {name: sa, seed: 7, restart: 3}
"#;
    let f = GraspFile::parse("example.yaml", text).unwrap();
    assert_eq!(f.grasps.len(), 1);
    assert_eq!(f.grasps[0].planner.restart, 3);
    assert_eq!(f.grasps[0].width, Some(0.043));
}

#[test]
fn bad_files_name_the_file_and_the_place() {
    let good = sample(2).to_text(Syntax::Yaml);
    let cases: Vec<(String, &str)> = vec![
        (
            good.replace("graspkit.grasps/1", "graspkit.grasps/9"),
            "format: unknown format version 'graspkit.grasps/9'",
        ),
        (
            good.replace("w: 0.99", "w: 1.99"),
            "grasps[0].pose.orientation",
        ),
        (good.replace("id: 1", "id: 0"), "grasps[1].id"),
        (good.replace("scale: 1.0", "scale: -1.0"), "object.scale"),
        (
            good.replace("epsilon: 0.12\n", "epsilon: .nan\n"),
            "grasps[0].quality",
        ),
        (
            good.replace("force_closure: true", "force_closure: maybe"),
            "g.yaml: YAML",
        ),
        (format!("{good}extra: 1\n"), "unknown field"),
        ("{\"format\": 1".into(), "line 1 column"),
    ];
    for (text, what) in cases {
        let e = GraspFile::parse("g.yaml", &text)
            .err()
            .unwrap_or_else(|| panic!("expected an error about {what}"))
            .to_string();
        assert!(e.starts_with("g.yaml: "), "{e}");
        assert!(e.contains(what), "expected '{what}' in: {e}");
    }
}

#[test]
fn lift_verdicts_round_trip_and_bad_ones_are_named() {
    let lift = |verdict: &str, slip: f64| LiftRecord {
        verdict: verdict.into(),
        slip,
        force: 40.0,
        mu: 0.8,
    };
    let mut f = sample(2);
    f.grasps[1].lift = Some(lift("held", 0.0012));
    for syntax in Syntax::ALL {
        assert_eq!(GraspFile::parse("g", &f.to_text(syntax)).unwrap(), f);
    }
    for (bad, what) in [
        (
            lift("floating", 0.0),
            "grasps[1].lift.verdict: must be one of held,",
        ),
        (
            lift("held", f64::NAN),
            "grasps[1].lift: slip must be >= 0 m",
        ),
        (lift("held", -0.1), "grasps[1].lift: slip must be >= 0 m"),
        (
            LiftRecord {
                force: 0.0,
                ..lift("dropped", 0.05)
            },
            "force > 0 N",
        ),
    ] {
        f.grasps[1].lift = Some(bad);
        let e = GraspFile::parse("g.yaml", &f.to_text(Syntax::Yaml))
            .unwrap_err()
            .to_string();
        assert!(e.contains(what), "expected '{what}' in: {e}");
    }
}

#[test]
fn writing_is_atomic_and_reads_back() {
    let dir = std::env::temp_dir().join(format!("graspkit_gf_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("g.json");
    let f = sample(4);
    f.write(&path, Syntax::Json).unwrap();
    assert_eq!(GraspFile::read(&path).unwrap(), f);
    // No temporary file is left next to it.
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    assert!(
        GraspFile::read(&dir.join("missing.json"))
            .unwrap_err()
            .to_string()
            .contains("missing.json: file")
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn garbage_never_panics(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = GraspFile::parse("fuzz", &text);
    }

    #[test]
    fn corrupted_files_parse_or_name_the_place(
        yaml in any::<bool>(),
        flips in prop::collection::vec((0.0f64..1.0, any::<u8>()), 1..6),
    ) {
        let text = sample(3).to_text(if yaml { Syntax::Yaml } else { Syntax::Json });
        let mut bytes = text.into_bytes();
        for (pos, b) in flips {
            let i = (pos * bytes.len() as f64) as usize % bytes.len();
            bytes[i] = b;
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Err(e) = GraspFile::parse("f.yaml", &text) {
            prop_assert!(e.to_string().starts_with("f.yaml: "), "{e}");
        }
    }

    #[test]
    fn truncated_files_are_errors_not_panics(cut in 0usize..2000) {
        let text = sample(2).to_text(Syntax::Json);
        let cut = cut.min(text.len() - 2);
        prop_assert!(GraspFile::parse("t.json", &text[..cut]).is_err());
    }
}
