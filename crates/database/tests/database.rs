//! The grasp database: round trips, review, replace, schema versions.

use graspkit_database::*;
use graspkit_grasp_file::*;
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};
use std::collections::BTreeMap;

fn file(object: &str, gripper: &str, n: usize) -> GraspFile {
    GraspFile {
        format: FORMAT.into(),
        object: ObjectInfo {
            name: object.into(),
            mesh: format!("{object}.stl"),
            scale: 1.0,
            center_of_mass: Xyz {
                x: 0.0,
                y: 0.0,
                z: 0.05,
            },
        },
        gripper: GripperInfo {
            name: gripper.into(),
        },
        quality_model: Some(QualityModelRecord {
            mu: 0.5,
            edges: 8,
            rho: 0.1,
        }),
        grasps: (0..n)
            .map(|i| GraspRecord {
                id: i as u64,
                pose: PoseJson {
                    position: Xyz {
                        x: 0.001 * i as f64,
                        y: 0.0,
                        z: 0.1,
                    },
                    orientation: QuatXyzw {
                        x: 0.0,
                        y: 0.0,
                        z: 0.0,
                        w: 1.0,
                    },
                },
                joints: BTreeMap::from([("j".to_string(), 0.01 * i as f64)]),
                width: Some(0.05),
                pregrasp_width: Some(0.085),
                pregrasp_joints: (i % 3 == 0).then(|| BTreeMap::from([("j".to_string(), 0.3)])),
                quality: QualityRecord {
                    epsilon: 0.2 - 0.001 * i as f64,
                    volume: 0.01,
                    force_closure: true,
                },
                energy: (i % 2 == 0).then_some(1.5),
                contacts: vec![ContactRecord {
                    link: "left".into(),
                    point: Xyz {
                        x: 0.0,
                        y: 0.025,
                        z: 0.1,
                    },
                    normal: Xyz {
                        x: 0.0,
                        y: -1.0,
                        z: 0.0,
                    },
                }],
                planner: PlannerRecord {
                    name: "antipodal".into(),
                    seed: u64::MAX - i as u64,
                    restart: i as u64,
                },
                lift: (i % 2 == 1).then(|| LiftRecord {
                    verdict: "held".into(),
                    slip: 0.001 * i as f64,
                    force: 40.0,
                    mu: 0.8,
                }),
            })
            .collect(),
    }
}

#[test]
fn a_grasp_file_round_trips_through_the_database() {
    let mut db = GraspDb::in_memory().unwrap();
    let f = file("mug", "robotiq-2f85", 25);
    let props = ObjectProperties {
        mesh_sha256: Some("abc".into()),
        volume: Some(1e-4),
        density: Some(1000.0),
        mass: Some(0.1),
        inertia: Some([[1e-5, 0.0, 0.0], [0.0, 2e-5, 0.0], [0.0, 0.0, 3e-5]]),
        mass_source: Some("mesh".into()),
    };
    let r = db.import(&f, "mug.yaml", &props, false).unwrap();
    assert_eq!(db.object_properties("mug").unwrap(), props);
    // A later import without properties keeps them.
    db.import(
        &file("mug", "robotiq-2f85", 0),
        "again",
        &Default::default(),
        false,
    )
    .unwrap();
    assert_eq!(db.object_properties("mug").unwrap(), props);
    assert_eq!(r.imported, 25);
    let back = db.export("mug", None).unwrap();
    assert_eq!(back.object, f.object);
    assert_eq!(back.gripper, f.gripper);
    assert_eq!(back.quality_model, f.quality_model);
    assert_eq!(back.grasps.len(), 25);
    // Everything but the id survives, in the same (best-first) order; seeds above i64::MAX too.
    for (a, b) in f.grasps.iter().zip(&back.grasps) {
        let mut b = b.clone();
        b.id = a.id;
        assert_eq!(*a, b);
    }
    let objects = db.objects().unwrap();
    assert_eq!(objects.len(), 1);
    assert_eq!(objects[0].mesh_sha256.as_deref(), Some("abc"));
    assert_eq!(
        objects[0].grippers,
        vec![GripperSummary {
            gripper: "robotiq-2f85".to_string(),
            grasps: 25,
            accepted: 0,
            rejected: 0,
            // Every odd grasp of `file` carries a "held" verdict.
            lift_tested: 12,
            lift_held: 12,
        }]
    );
}

#[test]
fn rejected_grasps_drop_out_of_export_and_selection_lists() {
    let mut db = GraspDb::in_memory().unwrap();
    db.import(
        &file("box", "barrett", 5),
        "box.yaml",
        &Default::default(),
        false,
    )
    .unwrap();
    let all = db.grasps("box", Some("barrett"), false).unwrap();
    let (best, second) = (all[0].id, all[1].id);
    db.review(&[best], Review::Rejected, Some("collides with the table"))
        .unwrap();
    db.review(&[second], Review::Accepted, None).unwrap();
    let listed = db.grasps("box", None, false).unwrap();
    assert_eq!(listed.len(), 4);
    assert!(listed.iter().all(|g| g.id != best));
    assert_eq!(listed[0].id, second);
    assert_eq!(listed[0].review, Review::Accepted);
    let with_rejected = db.grasps("box", None, true).unwrap();
    let r = with_rejected.iter().find(|g| g.id == best).unwrap();
    assert_eq!(r.review, Review::Rejected);
    assert_eq!(r.review_reason.as_deref(), Some("collides with the table"));
    assert_eq!(db.export("box", None).unwrap().grasps.len(), 4);
    assert_eq!(
        {
            let c = db.objects().unwrap()[0].grippers[0].clone();
            (c.gripper, c.grasps, c.accepted, c.rejected)
        },
        ("barrett".to_string(), 5, 1, 1)
    );
    // A missing id fails the whole review.
    let e = db
        .review(&[second, 999], Review::Rejected, None)
        .unwrap_err();
    assert!(e.to_string().contains("no grasp with id 999"), "{e}");
    assert_eq!(
        db.grasps("box", None, false).unwrap()[0].review,
        Review::Accepted
    );
}

#[test]
fn one_grasp_its_review_and_the_best_few_are_read_alone() {
    let mut db = GraspDb::in_memory().unwrap();
    db.import(&file("box", "barrett", 6), "a", &Default::default(), false)
        .unwrap();
    db.import(
        &file("box", "panda-hand", 6),
        "b",
        &Default::default(),
        false,
    )
    .unwrap();
    let all = db.grasps("box", None, true).unwrap();
    let (best, total) = db.best_grasps("box", 4).unwrap();
    assert_eq!(total, 12);
    assert_eq!(best, all[..4].to_vec(), "the first four of the full list");
    db.review(&[all[5].id], Review::Rejected, Some("hits the lid"))
        .unwrap();
    assert_eq!(
        db.review_of(all[5].id).unwrap(),
        (Review::Rejected, Some("hits the lid".to_string()))
    );
    assert_eq!(db.review_of(all[4].id).unwrap(), (Review::Pending, None));
    // Rejected grasps still count and are still listed by id.
    assert_eq!(db.best_grasps("box", 100).unwrap().0.len(), 12);
    let one = db.grasp("box", all[5].id).unwrap();
    assert_eq!((one.id, one.review), (all[5].id, Review::Rejected));
    assert_eq!(one.record, all[5].record);
    for e in [
        db.grasp("box", 999).unwrap_err(),
        db.review_of(999).unwrap_err(),
    ] {
        assert!(e.to_string().contains("no grasp with id 999"), "{e}");
    }
    assert!(db.grasp("ball", all[0].id).is_err());
    let info = db.object_info("box").unwrap();
    assert_eq!((info.mesh.as_str(), info.scale), ("box.stl", 1.0));
}

#[test]
fn imports_append_or_replace_per_object_and_gripper() {
    let mut db = GraspDb::in_memory().unwrap();
    db.import(&file("can", "a", 3), "1", &Default::default(), false)
        .unwrap();
    db.import(&file("can", "a", 4), "2", &Default::default(), false)
        .unwrap();
    db.import(&file("can", "b", 2), "3", &Default::default(), false)
        .unwrap();
    assert_eq!(db.grasps("can", Some("a"), false).unwrap().len(), 7);
    let r = db
        .import(&file("can", "a", 1), "4", &Default::default(), true)
        .unwrap();
    assert_eq!(r.replaced, 7);
    assert_eq!(db.grasps("can", Some("a"), false).unwrap().len(), 1);
    assert_eq!(db.grasps("can", Some("b"), false).unwrap().len(), 2);
    assert_eq!(db.grasps("can", None, false).unwrap().len(), 3);
}

#[test]
fn unknown_objects_are_named_with_the_known_ones() {
    let mut db = GraspDb::in_memory().unwrap();
    db.import(&file("mug", "g", 1), "m", &Default::default(), false)
        .unwrap();
    let e = db.export("cup", None).unwrap_err().to_string();
    assert!(e.contains("no object 'cup'") && e.contains("mug"), "{e}");
}

#[test]
fn schema_versions_are_checked_and_files_persist() {
    let dir = std::env::temp_dir().join(format!("graspkit_db_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("g.db");
    {
        let mut db = GraspDb::open(&path).unwrap();
        assert_eq!(db.version().unwrap(), schema::VERSION);
        db.import(&file("mug", "g", 2), "m", &Default::default(), false)
            .unwrap();
    }
    let db = GraspDb::open(&path).unwrap();
    assert_eq!(db.grasps("mug", None, false).unwrap().len(), 2);
    assert_eq!(db.integrity_check().unwrap(), "ok");
    drop(db);
    // A database from a newer graspkit is refused, not downgraded.
    testing::set_user_version(&path, schema::VERSION + 1).unwrap();
    let e = GraspDb::open(&path).err().unwrap().to_string();
    assert!(e.contains("is newer than this graspkit"), "{e}");
}

#[test]
fn a_version_1_database_is_migrated_keeping_its_grasps() {
    let dir = std::env::temp_dir().join(format!("graspkit_db_mig_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("v1.db");
    let _ = std::fs::remove_file(&path);
    testing::create_at_version(&path, 1).unwrap();
    testing::execute(
        &path,
        "INSERT INTO objects (name, mesh, scale, com_x, com_y, com_z) VALUES ('old', 'old.stl', 1, 0, 0, 0);
         INSERT INTO grippers (name) VALUES ('g');
         INSERT INTO imports (source, grasps) VALUES ('v1', 1);
         INSERT INTO grasps (object_id, gripper_id, px, py, pz, qx, qy, qz, qw, joints, epsilon, volume,
             force_closure, contacts, planner, seed, restart, import_id)
         VALUES (1, 1, 0, 0, 0.1, 0, 0, 0, 1, '{}', 0.1, 0.01, 1, '[]', 'sa', 1, 0, 1);",
    )
    .unwrap();
    let db = GraspDb::open(&path).unwrap();
    assert_eq!(db.version().unwrap(), schema::VERSION);
    const { assert!(schema::VERSION >= 2) };
    let g = db.grasps("old", None, false).unwrap();
    assert_eq!(g.len(), 1);
    assert_eq!(g[0].record.quality.epsilon, 0.1);
    // Version 3's pre-grasp posture: none for grasps stored before it.
    assert_eq!(g[0].record.pregrasp_joints, None);
    assert_eq!(
        db.object_properties("old").unwrap(),
        ObjectProperties::default()
    );
    // Version 4's lift verdict: none for grasps stored before it.
    assert_eq!(g[0].record.lift, None);
    drop(db);
    for (column, value, what) in [
        ("lift", "'{\"verdict\": 3}'", "lift-test results"),
        ("pregrasp_joints", "'not json'", "pre-grasp joints"),
    ] {
        testing::execute(&path, &format!("UPDATE grasps SET {column} = {value}")).unwrap();
        let e = GraspDb::open(&path)
            .unwrap()
            .grasps("old", None, false)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&format!("grasp 1: stored {what} are not valid JSON")),
            "{e}"
        );
        testing::execute(&path, &format!("UPDATE grasps SET {column} = NULL")).unwrap();
    }
}
