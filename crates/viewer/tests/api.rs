//! The viewer's HTTP API over a real database: what the page reads, the review it writes
//! (checked in the database, with its undo), and every refusal: unknown objects and
//! grasps, bad bodies, foreign hosts, missing tokens, read-only grasp files, mesh paths
//! leaving the mesh folder.

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use graspkit::GripperRef;
use graspkit::plan::{PlanRequest, plan};
use graspkit::view::{Review, ViewSource, Viewer, ViewerOptions};
use graspkit_service::{ServeOptions, Token};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use tower::ServiceExt;

/// A folder with `box.stl` and `grasps.db` holding 12 planned grasps of it.
fn database() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let mesh = dir.path().join("box.stl");
    graspkit::mesh::make_mesh(
        &graspkit::mesh::ShapeSpec::Box {
            size: [0.05, 0.06, 0.12],
        },
        &mesh,
    )
    .unwrap();
    let mut r = PlanRequest::new(&mesh, GripperRef::named("robotiq-2f85"));
    (r.budget.grasps, r.budget.max_restarts) = (12, Some(64));
    let outcome = plan(&r, &|_| {}).unwrap();
    // As `plan --db` records it: the mesh named relative to the database's folder.
    let mut file = outcome.file.clone();
    file.object.mesh = "box.stl".into();
    let db = dir.path().join("grasps.db");
    graspkit::db::import_grasps(&db, &file, "test", &outcome.object_properties(), false).unwrap();
    (dir, db)
}

fn viewer(source: ViewSource, mesh_dir: Option<&Path>) -> Arc<Viewer> {
    Arc::new(
        Viewer::open(&ViewerOptions {
            source,
            mesh_dir: mesh_dir.map(Path::to_path_buf),
            gripper_urdfs: vec![],
            replays: vec![],
        })
        .unwrap(),
    )
}

fn app(v: Arc<Viewer>) -> Router {
    graspkit_viewer::router(v, ServeOptions::default(), true)
}

async fn call(app: &Router, req: Request<Body>) -> (StatusCode, Value) {
    let res = app.clone().oneshot(req).await.unwrap();
    let status = res.status();
    let bytes = axum::body::to_bytes(res.into_body(), 64 << 20)
        .await
        .unwrap();
    let value = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    (status, value)
}

fn get(path: &str) -> Request<Body> {
    Request::get(path)
        .header(header::HOST, "127.0.0.1:8090")
        .body(Body::empty())
        .unwrap()
}

fn post(path: &str, body: &str) -> Request<Body> {
    Request::post(path)
        .header(header::HOST, "localhost:8090")
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .unwrap()
}

fn reviews(db: &Path) -> Vec<(i64, Review)> {
    let d = graspkit_database::GraspDb::open(db).unwrap();
    d.grasps("box", None, true)
        .unwrap()
        .into_iter()
        .map(|g| (g.id, g.review))
        .collect()
}

#[tokio::test]
async fn the_page_reads_the_database_and_reviews_land_in_it() {
    let (_dir, db) = database();
    let app = app(viewer(ViewSource::Database(db.clone()), None));
    let (s, info) = call(&app, get("/api/info")).await;
    assert_eq!(s, StatusCode::OK, "{info}");
    assert_eq!(info["writable"], true);
    assert_eq!(info["objects"][0]["name"], "box");
    assert_eq!(info["objects"][0]["grippers"][0]["grasps"], 12);

    let (s, grasps) = call(&app, get("/api/objects/box/grasps")).await;
    assert_eq!(s, StatusCode::OK);
    let list = grasps["grasps"].as_array().unwrap();
    assert_eq!(list.len(), 12);
    assert_eq!(grasps["total"], 12);
    let eps: Vec<f64> = list
        .iter()
        .map(|g| g["quality"]["epsilon"].as_f64().unwrap())
        .collect();
    assert!(eps.windows(2).all(|w| w[0] >= w[1]), "best first: {eps:?}");
    assert_eq!(list[0]["review"], "pending");
    assert!(list[0]["pose"]["orientation"]["w"].is_number());
    assert!(grasps["quality_model"]["mu"].as_f64().unwrap() > 0.0);

    // The mesh: a box has 8 corners and 12 triangles, in metres.
    let (s, mesh) = call(&app, get("/api/objects/box/mesh")).await;
    assert_eq!(s, StatusCode::OK, "{mesh}");
    let positions = mesh["mesh"]["positions"].as_array().unwrap();
    assert_eq!(mesh["mesh"]["indices"].as_array().unwrap().len(), 36);
    let max = positions
        .iter()
        .map(|v| v.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert!((max - 0.06).abs() < 1e-6, "half the box's height: {max}");
    assert_eq!(mesh["changed_since_import"], false);

    // The posed gripper: every vertex within reach of the grasp frame's origin.
    let id = list[0]["id"].as_i64().unwrap();
    let (s, detail) = call(&app, get(&format!("/api/objects/box/grasps/{id}"))).await;
    assert_eq!(s, StatusCode::OK, "{detail}");
    assert_eq!(detail["grasp"]["gripper"], "robotiq-2f85");
    assert_eq!(detail["grasp"]["id"], id);
    let contacts = detail["grasp"]["contacts"].as_array().unwrap();
    assert_eq!(contacts.len() as u64, list[0]["contacts"].as_u64().unwrap());
    assert!(contacts[0]["normal"]["x"].is_number());
    assert!(detail.get("gripper_note").is_none());
    let links = detail["links"].as_array().unwrap();
    assert!(links.len() >= 3, "{} links", links.len());
    let p = &list[0]["pose"]["position"];
    let origin = ["x", "y", "z"].map(|k| p[k].as_f64().unwrap());
    for l in links {
        for v in l["mesh"]["positions"].as_array().unwrap().chunks(3) {
            let d: f64 = (0..3)
                .map(|k| (v[k].as_f64().unwrap() - origin[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(d < 0.3, "a link vertex {d} m from the grasp frame");
        }
    }

    // Review, then undo with the previous state the answer gave.
    let (s, change) = call(
        &app,
        post(
            &format!("/api/grasps/{id}/review"),
            r#"{"review": "rejected"}"#,
        ),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{change}");
    assert_eq!(change["previous"], "pending");
    assert!(reviews(&db).contains(&(id, Review::Rejected)));
    let undo = format!(r#"{{"review": {}}}"#, change["previous"]);
    let (s, _) = call(&app, post(&format!("/api/grasps/{id}/review"), &undo)).await;
    assert_eq!(s, StatusCode::OK);
    assert!(reviews(&db).iter().all(|(_, r)| *r == Review::Pending));

    // A reason is stored with the review, and undo gives back the reason before.
    let body = r#"{"review": "rejected", "reason": "  fingers hit the lid "}"#;
    let (s, change) = call(&app, post(&format!("/api/grasps/{id}/review"), body)).await;
    assert_eq!(s, StatusCode::OK, "{change}");
    assert_eq!(change["reason"], "fingers hit the lid");
    assert!(change["previous_reason"].is_null());
    let d = graspkit_database::GraspDb::open(&db).unwrap();
    let stored = d.grasp("box", id).unwrap();
    assert_eq!(stored.review_reason.as_deref(), Some("fingers hit the lid"));
    let (_, listed) = call(&app, get("/api/objects/box/grasps")).await;
    assert_eq!(listed["grasps"][0]["review_reason"], "fingers hit the lid");
    let undo = format!(
        r#"{{"review": {}, "reason": {}}}"#,
        change["previous"], change["previous_reason"]
    );
    call(&app, post(&format!("/api/grasps/{id}/review"), &undo)).await;
    let stored = d.grasp("box", id).unwrap();
    assert_eq!(
        (stored.review, stored.review_reason),
        (Review::Pending, None)
    );
    for bad in ["x".repeat(201), "two\nlines".to_string()] {
        let body = format!(r#"{{"review": "accepted", "reason": "{bad}"}}"#);
        let (s, e) = call(&app, post(&format!("/api/grasps/{id}/review"), &body)).await;
        assert_eq!(s, StatusCode::BAD_REQUEST, "{e}");
    }
}

#[tokio::test]
async fn unknown_names_bad_bodies_and_foreign_hosts_are_refused() {
    let (_dir, db) = database();
    let app = app(viewer(ViewSource::Database(db.clone()), None));
    let cases = [
        (get("/api/objects/nothing/grasps"), StatusCode::NOT_FOUND),
        (get("/api/objects/box/grasps/999999"), StatusCode::NOT_FOUND),
        (get("/api/objects/box/grasps/x"), StatusCode::BAD_REQUEST),
        (get("/api/replays/0"), StatusCode::NOT_FOUND),
        (
            get("/api/replays/18446744073709551616"),
            StatusCode::BAD_REQUEST,
        ),
        (get("/etc/passwd"), StatusCode::NOT_FOUND),
        (
            post("/api/grasps/1/review", r#"{"review": "maybe"}"#),
            StatusCode::UNPROCESSABLE_ENTITY,
        ),
        (
            post("/api/grasps/1/review", r#"{"review": "accepted", "x": 1}"#),
            StatusCode::UNPROCESSABLE_ENTITY,
        ),
        (post("/api/grasps/1/review", "{"), StatusCode::BAD_REQUEST),
        (
            post("/api/grasps/999999/review", r#"{"review": "accepted"}"#),
            StatusCode::NOT_FOUND,
        ),
        (
            post(
                "/api/grasps/1/review",
                &format!(r#"{{"review": "accepted", "pad": "{}"}}"#, "x".repeat(8192)),
            ),
            StatusCode::PAYLOAD_TOO_LARGE,
        ),
        (post("/api/info", "{}"), StatusCode::METHOD_NOT_ALLOWED),
        (
            Request::get("/api/info")
                .header(header::HOST, "evil.example:8090")
                .body(Body::empty())
                .unwrap(),
            StatusCode::MISDIRECTED_REQUEST,
        ),
        (
            Request::post("/api/grasps/1/review")
                .header(header::HOST, "localhost")
                .body(Body::from(r#"{"review": "accepted"}"#))
                .unwrap(),
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
        ),
    ];
    for (req, want) in cases {
        let what = format!("{} {}", req.method(), req.uri());
        let (s, body) = call(&app, req).await;
        assert_eq!(s, want, "{what}: {body}");
        assert!(
            body["error"].is_string(),
            "{what}: a JSON error, got {body}"
        );
    }
    assert!(
        reviews(&db).iter().all(|(_, r)| *r == Review::Pending),
        "nothing was written"
    );
}

#[tokio::test]
async fn with_a_token_only_the_page_is_open() {
    let (_dir, db) = database();
    let options = ServeOptions {
        token: Some(Token::new("0123456789abcdef-viewer").unwrap()),
        ..ServeOptions::default()
    };
    let app = graspkit_viewer::router(viewer(ViewSource::Database(db), None), options, true);
    for (path, want) in [
        ("/", StatusCode::OK),
        ("/viewer.js", StatusCode::OK),
        ("/health", StatusCode::OK),
        ("/api/info", StatusCode::UNAUTHORIZED),
    ] {
        let res = app.clone().oneshot(get(path)).await.unwrap();
        assert_eq!(res.status(), want, "{path}");
    }
    let authorised = Request::get("/api/info")
        .header(header::HOST, "localhost")
        .header(header::AUTHORIZATION, "Bearer 0123456789abcdef-viewer")
        .body(Body::empty())
        .unwrap();
    assert_eq!(call(&app, authorised).await.0, StatusCode::OK);
    // The page is served with its script and a policy that allows no other origin.
    let res = app.clone().oneshot(get("/")).await.unwrap();
    let csp = res.headers()[header::CONTENT_SECURITY_POLICY]
        .to_str()
        .unwrap()
        .to_string();
    assert!(csp.starts_with("default-src 'self'"), "{csp}");
    let html = axum::body::to_bytes(res.into_body(), 1 << 20)
        .await
        .unwrap();
    assert!(
        std::str::from_utf8(&html)
            .unwrap()
            .contains(r#"src="/viewer.js""#)
    );
}

#[tokio::test]
async fn a_grasp_file_is_shown_read_only() {
    let (dir, db) = database();
    let file = graspkit::db::export_grasps(&db, "box", None).unwrap();
    let grasps = dir.path().join("box.grasps.json");
    file.write(&grasps, graspkit::Syntax::Json).unwrap();
    let app = app(viewer(
        ViewSource::GraspFile {
            object: dir.path().join("box.stl"),
            grasps,
        },
        None,
    ));
    let (_, info) = call(&app, get("/api/info")).await;
    assert_eq!(info["writable"], false);
    let (s, mesh) = call(&app, get("/api/objects/box/mesh")).await;
    assert_eq!(s, StatusCode::OK, "{mesh}");
    let (s, body) = call(
        &app,
        post("/api/grasps/1/review", r#"{"review": "accepted"}"#),
    )
    .await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("reviews are saved in a database"),
        "{body}"
    );
}

#[tokio::test]
async fn object_meshes_are_read_from_the_mesh_folder_only() {
    let (dir, db) = database();
    // The database names a mesh outside the folder: neither the path nor `..` reach it.
    graspkit_database::testing::execute(&db, "UPDATE objects SET mesh = '../box.stl'").unwrap();
    let folder = dir.path().join("meshes");
    std::fs::create_dir(&folder).unwrap();
    let app = app(viewer(ViewSource::Database(db.clone()), Some(&folder)));
    let (s, body) = call(&app, get("/api/objects/box/mesh")).await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{body}");
    assert!(
        body["error"].as_str().unwrap().contains("--mesh-dir"),
        "{body}"
    );
    // The same file name inside the folder is found (and differs from the imported one).
    graspkit::mesh::make_mesh(
        &graspkit::mesh::ShapeSpec::Box {
            size: [0.05, 0.06, 0.2],
        },
        &folder.join("box.stl"),
    )
    .unwrap();
    let (s, body) = call(&app, get("/api/objects/box/mesh")).await;
    assert_eq!(s, StatusCode::OK, "{body}");
    assert_eq!(body["changed_since_import"], true);
}

#[test]
fn a_missing_database_or_an_empty_start_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let open = |source| {
        Viewer::open(&ViewerOptions {
            source,
            mesh_dir: None,
            gripper_urdfs: vec![],
            replays: vec![],
        })
    };
    let e = open(ViewSource::Database(dir.path().join("none.db")))
        .err()
        .unwrap();
    assert_eq!(e.kind(), graspkit::ErrorKind::BadInput);
    assert!(e.to_string().contains("none.db"), "{e}");
    let e = open(ViewSource::Recordings).err().unwrap();
    assert_eq!(e.kind(), graspkit::ErrorKind::BadInput);
    let e = open(ViewSource::Database(dir.path().to_path_buf()))
        .err()
        .unwrap();
    assert_eq!(e.kind(), graspkit::ErrorKind::BadInput, "{e}");
}

#[tokio::test]
async fn a_grasp_of_an_unknown_gripper_comes_without_links_and_says_why() {
    let (_dir, db) = database();
    graspkit_database::testing::execute(&db, "UPDATE grippers SET name = 'my-hand'").unwrap();
    let app = app(viewer(ViewSource::Database(db), None));
    let (_, grasps) = call(&app, get("/api/objects/box/grasps")).await;
    let id = grasps["grasps"][0]["id"].as_i64().unwrap();
    let (s, detail) = call(&app, get(&format!("/api/objects/box/grasps/{id}"))).await;
    assert_eq!(s, StatusCode::OK, "{detail}");
    assert_eq!(detail["links"].as_array().unwrap().len(), 0);
    assert!(!detail["grasp"]["contacts"].as_array().unwrap().is_empty());
    let note = detail["gripper_note"].as_str().unwrap();
    assert!(
        note.contains("my-hand") && note.contains("--gripper-urdf"),
        "{note}"
    );
}
