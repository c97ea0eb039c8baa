//! A request's grasp is a pose file or the pose itself (what the Python bindings pass):
//! both forms must give the same grasp, and a mistyped given pose must name its field.

use graspkit::grasp::{GraspPoseFile, GraspPoseSource};
use graspkit::inhand::{CapabilityRequest, capability, capability_on};
use graspkit::mesh::{ShapeSpec, load_mesh, make_mesh};
use graspkit_spatial::{QuatXyzw, Xyz};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A plate held off its centre, turned 0.3 rad about z of O.
fn given_pose() -> GraspPoseFile {
    let (s, c) = (0.15f64.sin(), 0.15f64.cos());
    GraspPoseFile {
        position: Xyz {
            x: 0.004,
            y: 0.0,
            z: -0.01,
        },
        orientation: QuatXyzw {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        },
        joints: BTreeMap::new(),
    }
}

#[test]
fn json_strings_are_files_and_objects_are_poses() {
    let file: GraspPoseSource = serde_json::from_str("\"a/b.json\"").unwrap();
    assert_eq!(file, GraspPoseSource::File(PathBuf::from("a/b.json")));
    let text = serde_json::to_string(&given_pose()).unwrap();
    let given: GraspPoseSource = serde_json::from_str(&text).unwrap();
    assert_eq!(given, GraspPoseSource::Given(given_pose()));
    // Serializing gives back the same JSON, so requests round-trip.
    assert_eq!(serde_json::to_string(&given).unwrap(), text);
}

#[test]
fn a_mistyped_given_pose_names_the_field() {
    let e = serde_json::from_str::<GraspPoseSource>(
        r#"{"position": {"x": 0, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}, "joint": {}}"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("joint"), "{e}");
    let e = serde_json::from_str::<GraspPoseSource>("[1, 2]")
        .unwrap_err()
        .to_string();
    assert!(e.contains("grasp pose file's path"), "{e}");
}

#[test]
fn a_given_pose_is_the_same_grasp_as_its_file() {
    let dir = tempfile::tempdir().unwrap();
    let plate = dir.path().join("plate.stl");
    make_mesh(
        &ShapeSpec::Box {
            size: [0.06, 0.008, 0.06],
        },
        &plate,
    )
    .unwrap();
    let pose_file = dir.path().join("grasp.json");
    std::fs::write(&pose_file, serde_json::to_vec(&given_pose()).unwrap()).unwrap();
    let with = |pose: GraspPoseSource| CapabilityRequest {
        pose: Some(pose),
        ..CapabilityRequest::new(&plate)
    };
    let from_file = capability(&with(pose_file.into())).unwrap();
    let mesh = load_mesh(&plate, 1.0).unwrap();
    let given = capability_on(&with(GraspPoseSource::Given(given_pose())), &mesh).unwrap();
    assert_eq!(from_file, given);
    // The pose matters: at the mesh frame the levers differ.
    let centred = capability(&CapabilityRequest::new(&plate)).unwrap();
    assert_ne!(centred.primitives, given.primitives);
}

#[test]
fn a_bad_given_pose_is_named_by_its_field() {
    let dir = tempfile::tempdir().unwrap();
    let ball = dir.path().join("ball.stl");
    make_mesh(
        &ShapeSpec::Sphere {
            radius: 0.02,
            segments: 16,
            rings: 8,
        },
        &ball,
    )
    .unwrap();
    let mut pose = given_pose();
    pose.orientation.w = f64::NAN;
    let e = capability(&CapabilityRequest {
        pose: Some(GraspPoseSource::Given(pose)),
        ..CapabilityRequest::new(&ball)
    })
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("pose: "), "{e}");
}
