//! The selection service caches an object's stored grasps; a write to the database by
//! anyone else (a `db import` while the service runs) must show in the next answer.

use graspkit::GripperRef;
use graspkit::plan::{PlanRequest, plan};
use graspkit::select::{SelectRequest, SelectionService};
use std::path::Path;

#[test]
fn a_concurrent_import_shows_in_the_next_selection() {
    let dir = std::env::temp_dir().join(format!("graspkit-cache-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mesh = dir.join("box.stl");
    let spec = graspkit::mesh::ShapeSpec::Box {
        size: [0.05, 0.06, 0.12],
    };
    graspkit::mesh::make_mesh(&spec, &mesh).unwrap();
    let planned = |grasps| {
        plan(
            &{
                let mut r = PlanRequest::new(&mesh, GripperRef::named("panda-hand"));
                (r.budget.grasps, r.budget.max_restarts) = (grasps, Some(32));
                r
            },
            &|_| {},
        )
        .unwrap()
    };
    let (twenty, eight) = (planned(20), planned(8));
    let db = dir.join("grasps.db");
    let _ = std::fs::remove_file(&db);
    let import = |o: &graspkit::plan::PlanOutcome| {
        graspkit::db::import_grasps(&db, &o.file, "test", &o.object_properties(), true).unwrap()
    };
    import(&twenty);
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/select.yaml");
    let service = SelectionService::open(&db, &config).unwrap();
    let request: SelectRequest = serde_json::from_str(
        r#"{"object": "box", "object_pose": {"position": {"x": 0.55, "y": 0, "z": 0.06}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}}"#,
    )
    .unwrap();
    let candidates = || service.select(&request, None).unwrap().candidates;
    assert_eq!(candidates(), 20);
    assert_eq!(candidates(), 20, "a cache hit answers the same");
    // Another connection replaces the grasps: the cache must not answer from before.
    import(&eight);
    assert_eq!(candidates(), 8);
    import(&twenty);
    assert_eq!(candidates(), 20);
}
