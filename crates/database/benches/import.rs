//! Importing and reading grasps: `cargo bench -p graspkit-database --bench import`.

use graspkit_database::GraspDb;
use graspkit_grasp_file::*;
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};
use std::collections::BTreeMap;

fn main() {
    divan::main();
}

/// A file of `n` jaw grasps with eight contacts each, like `graspkit plan` writes.
fn file(n: usize) -> GraspFile {
    let contact = |k: usize| ContactRecord {
        link: if k < 4 { "left_finger" } else { "right_finger" }.into(),
        point: Xyz {
            x: 0.001 * k as f64,
            y: 0.025,
            z: 0.1,
        },
        normal: Xyz {
            x: 0.0,
            y: -1.0,
            z: 0.0,
        },
    };
    GraspFile {
        format: FORMAT.into(),
        object: ObjectInfo {
            name: "bottle".into(),
            mesh: "bottle.stl".into(),
            scale: 1.0,
            center_of_mass: Xyz {
                x: 0.0,
                y: 0.0,
                z: 0.09,
            },
        },
        gripper: GripperInfo {
            name: "robotiq-2f85".into(),
        },
        quality_model: Some(QualityModelRecord {
            mu: 0.5,
            edges: 8,
            rho: 0.14,
        }),
        grasps: (0..n)
            .map(|i| GraspRecord {
                id: i as u64,
                pose: PoseJson {
                    position: Xyz {
                        x: 1e-6 * i as f64,
                        y: 0.0,
                        z: 0.05,
                    },
                    orientation: QuatXyzw {
                        x: 0.0,
                        y: 0.0,
                        z: 0.0,
                        w: 1.0,
                    },
                },
                joints: BTreeMap::from([
                    ("left_finger_joint".to_string(), 0.035),
                    ("right_finger_joint".to_string(), 0.035),
                ]),
                width: Some(0.07),
                pregrasp_width: Some(0.085),
                pregrasp_joints: None,
                quality: QualityRecord {
                    epsilon: 0.05,
                    volume: 0.003,
                    force_closure: true,
                },
                energy: None,
                contacts: (0..8).map(contact).collect(),
                planner: PlannerRecord {
                    name: "antipodal".into(),
                    seed: 1,
                    restart: i as u64 / 10,
                },
                lift: None,
            })
            .collect(),
    }
}

/// 100,000 grasps into a new database file, one transaction.
#[divan::bench(sample_count = 5)]
fn import_100k_grasps(bencher: divan::Bencher) {
    let f = file(100_000);
    let dir = std::env::temp_dir().join(format!("graspkit_bench_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut k = 0;
    bencher.bench_local(|| {
        k += 1;
        let path = dir.join(format!("b{k}.db"));
        let mut db = GraspDb::open(&path).unwrap();
        let r = db.import(&f, "bench", &Default::default(), false).unwrap();
        drop(db);
        let _ = std::fs::remove_file(&path);
        r.imported
    });
}

/// Reading an object's 150 grasps, best first (what a selection request starts with).
#[divan::bench]
fn read_150_grasps(bencher: divan::Bencher) {
    let mut db = GraspDb::in_memory().unwrap();
    db.import(&file(150), "bench", &Default::default(), false)
        .unwrap();
    bencher.bench_local(|| {
        db.grasps("bottle", Some("robotiq-2f85"), false)
            .unwrap()
            .len()
    });
}
