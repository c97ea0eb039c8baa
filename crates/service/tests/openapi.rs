//! `docs/openapi.yaml` describes what the service really answers: real reports (a plan
//! imported into a database, then selected) are checked against the document's schemas,
//! which list every field as required and allow no others, so a field added to or
//! removed from a report without the document fails here.

use graspkit::GripperRef;
use graspkit::plan::{PlanRequest, plan};
use graspkit::select::{SelectRequest, SelectionService};
use graspkit_service::{ErrorBody, Health};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn document() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/openapi.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    serde_saphyr::from_str(&text).unwrap()
}

/// Follows `$ref: "#/a/b"` within the document.
fn resolve<'a>(root: &'a Value, schema: &'a Value) -> &'a Value {
    match schema.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let mut v = root;
            for part in r.trim_start_matches("#/").split('/') {
                v = &v[part];
            }
            resolve(root, v)
        }
        None => schema,
    }
}

/// The ways `value` breaks `schema` (the subset of OpenAPI 3.0 the document uses), each
/// with its place.
fn violations(root: &Value, schema: &Value, value: &Value, at: &str) -> Vec<String> {
    let schema = resolve(root, schema);
    let mut out = Vec::new();
    if value.is_null() {
        if schema.get("nullable") != Some(&Value::Bool(true)) {
            out.push(format!("{at}: null but not nullable"));
        }
        return out;
    }
    let ty = schema.get("type").and_then(Value::as_str).unwrap_or("");
    let type_ok = match ty {
        "object" => value.is_object(),
        "array" => value.is_array(),
        "string" => value.is_string(),
        "number" => value.is_number(),
        "integer" => value.is_u64() || value.is_i64(),
        "boolean" => value.is_boolean(),
        _ => true,
    };
    if !type_ok {
        out.push(format!("{at}: expected {ty}, got {value}"));
        return out;
    }
    if let Some(allowed) = schema.get("enum").and_then(Value::as_array)
        && !allowed.contains(value)
    {
        out.push(format!("{at}: {value} is not one of {allowed:?}"));
    }
    if let Some(items) = schema.get("items") {
        for (i, v) in value.as_array().into_iter().flatten().enumerate() {
            out.extend(violations(root, items, v, &format!("{at}[{i}]")));
        }
    }
    let Some(object) = value.as_object() else {
        return out;
    };
    let props = schema.get("properties").and_then(Value::as_object);
    for name in schema
        .get("required")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        let name = name.as_str().unwrap();
        if !object.contains_key(name) {
            out.push(format!("{at}: missing required '{name}'"));
        }
    }
    for (k, v) in object {
        match props.and_then(|p| p.get(k)) {
            Some(s) => out.extend(violations(root, s, v, &format!("{at}.{k}"))),
            None => match schema.get("additionalProperties") {
                Some(Value::Bool(false)) => out.push(format!("{at}: undocumented field '{k}'")),
                Some(s) if s.is_object() => {
                    out.extend(violations(root, s, v, &format!("{at}.{k}")))
                }
                _ => {}
            },
        }
    }
    out
}

fn response_schema<'a>(doc: &'a Value, path: &str, method: &str, status: &str) -> &'a Value {
    &doc["paths"][path][method]["responses"][status]["content"]["application/json"]["schema"]
}

fn assert_valid(doc: &Value, schema: &Value, value: &Value, what: &str) {
    let v = violations(doc, schema, value, what);
    assert!(
        v.is_empty(),
        "{what} does not match docs/openapi.yaml:\n{}",
        v.join("\n")
    );
}

/// A database with planned Panda-hand grasps of a box, and the example configuration.
fn service() -> (SelectionService, PathBuf) {
    service_with("select.yaml")
}

/// The same with the example configuration `config` (in `examples/`).
fn service_with(config: &str) -> (SelectionService, PathBuf) {
    let dir =
        std::env::temp_dir().join(format!("graspkit-openapi-{}-{config}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mesh = dir.join("box.stl");
    graspkit::mesh::make_mesh(
        &graspkit::mesh::ShapeSpec::Box {
            size: [0.05, 0.06, 0.12],
        },
        &mesh,
    )
    .unwrap();
    let outcome = plan(
        &{
            let mut r = PlanRequest::new(&mesh, GripperRef::named("panda-hand"));
            (r.budget.grasps, r.budget.max_restarts) = (30, Some(32));
            r
        },
        &|_| {},
    )
    .unwrap();
    let db = dir.join("grasps.db");
    let _ = std::fs::remove_file(&db);
    graspkit::db::import_grasps(
        &db,
        &outcome.file,
        "test",
        &outcome.object_properties(),
        false,
    )
    .unwrap();
    let config = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(config);
    (SelectionService::open(&db, &config).unwrap(), dir)
}

#[test]
fn a_selection_with_the_arm_motion_matches_the_document() {
    let doc = document();
    let (service, _dir) = service_with("select_motion.yaml");
    let pose = serde_json::json!({"position": {"x": 0.55, "y": 0.0, "z": 0.06},
                                  "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}});
    let request = |target: Option<&str>| -> SelectRequest {
        serde_json::from_value(serde_json::json!({
            "object": "box",
            "object_pose": pose,
            "scene": {"objects": [
                {"name": "table", "type": "box", "size": {"x": 1.0, "y": 1.0, "z": 0.02},
                 "pose": {"position": {"x": 0.55, "y": 0, "z": -0.011},
                          "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}},
                {"name": "box", "type": "box", "size": {"x": 0.05, "y": 0.06, "z": 0.12},
                 "pose": pose}]},
            "target": target,
            "top": 1
        }))
        .unwrap()
    };
    let report = service.select(&request(Some("box")), None).unwrap();
    let best = report.best.unwrap_or_else(|| {
        panic!(
            "{:#?}",
            report
                .ranked
                .iter()
                .map(|r| (
                    r.status,
                    format!("{:?}", r.detail)
                        .chars()
                        .take(160)
                        .collect::<String>()
                ))
                .collect::<Vec<_>>()
        )
    });
    let answer = serde_json::to_value(&report).unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/select", "post", "200"),
        &answer,
        "POST /select with a motion",
    );
    let chosen = answer["ranked"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["grasp_id"] == best)
        .unwrap();
    assert!(
        !chosen["detail"]["motion"]["trajectory"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    // Without the target the box is an obstacle; the answer says which object it was.
    let report = service.select(&request(None), None).unwrap();
    assert!(
        report.notes.iter().any(|n| n.contains("'box'")),
        "{:?}",
        report.notes
    );
    let answer = serde_json::to_value(&report).unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/select", "post", "200"),
        &answer,
        "POST /select with notes",
    );
}

#[test]
fn the_answers_match_the_document() {
    let doc = document();
    let (service, _dir) = service();
    let request: SelectRequest = serde_json::from_value(serde_json::json!({
        "object": "box",
        "object_pose": {"position": {"x": 0.55, "y": 0.0, "z": 0.06},
                        "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
        "scene": {"objects": [{"name": "table", "type": "box",
            "size": {"x": 1.0, "y": 1.0, "z": 0.02},
            "pose": {"position": {"x": 0.55, "y": 0, "z": -0.011},
                     "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}}]},
        "top": 3
    }))
    .unwrap();
    let report = service.select(&request, None).unwrap();
    assert!(
        report.best.is_some(),
        "a box on a table in reach has a feasible grasp"
    );
    let statuses: Vec<&str> = report.ranked.iter().map(|r| r.status).collect();
    assert!(statuses.contains(&"feasible"), "{statuses:?}");
    let answer = serde_json::to_value(&report).unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/select", "post", "200"),
        &answer,
        "POST /select",
    );

    let objects = service.with_db(graspkit::db::list).unwrap();
    let answer = serde_json::to_value(&objects).unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/objects", "get", "200"),
        &answer,
        "GET /objects",
    );
    assert!(answer[0]["mesh_sha256"].is_string() && answer[0]["mass"].is_number());

    let health = serde_json::to_value(Health { status: "ok" }).unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/health", "get", "200"),
        &health,
        "GET /health",
    );
    let e = service
        .select(
            &SelectRequest {
                object: "ghost".into(),
                ..request
            },
            None,
        )
        .unwrap_err();
    let body = serde_json::to_value(ErrorBody {
        error: e.to_string(),
    })
    .unwrap();
    assert_valid(
        &doc,
        response_schema(&doc, "/select", "post", "404"),
        &body,
        "a 404",
    );
}

#[test]
fn the_request_schema_is_the_request_type() {
    let doc = document();
    let schema =
        &doc["paths"]["/select"]["post"]["requestBody"]["content"]["application/json"]["schema"];
    let full = serde_json::json!({
        "object": "box",
        "object_pose": {"position": {"x": 0.5, "y": 0, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
        "reference_pose": {"position": {"x": 0.5, "y": 0, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}},
        "gripper": "panda-hand",
        "top": 2,
        "scene": {"objects": [{"name": "can", "type": "cylinder", "radius": 0.03, "height": 0.1,
            "pose": {"position": {"x": 0.6, "y": 0.1, "z": 0.05}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}}]}
    });
    assert_valid(&doc, schema, &full, "a full request");
    // Every property the document names is one the service reads ...
    let documented: Vec<&String> = schema["properties"].as_object().unwrap().keys().collect();
    let parsed: SelectRequest = serde_json::from_value(full.clone()).unwrap();
    let written = serde_json::to_value(&parsed).unwrap();
    for k in &documented {
        assert!(
            written.get(k.as_str()).is_some(),
            "documented '{k}' is not in SelectRequest"
        );
    }
    // ... and the request type has no field the document leaves out.
    for k in written.as_object().unwrap().keys() {
        assert!(
            documented.contains(&k),
            "SelectRequest field '{k}' is undocumented"
        );
    }
    let mut unknown = full;
    unknown["tele"] = 1.into();
    assert!(serde_json::from_value::<SelectRequest>(unknown).is_err());
}

#[test]
fn the_documented_limits_are_the_defaults() {
    let doc = document();
    let limits = graspkit::access::RequestLimits::default();
    let props = &doc["paths"]["/select"]["post"]["requestBody"]["content"]["application/json"]["schema"]
        ["properties"];
    assert_eq!(props["top"]["maximum"], limits.max_top as u64);
    assert_eq!(
        props["scene"]["properties"]["objects"]["maxItems"],
        limits.max_scene_objects as u64
    );
    let text = doc["info"]["description"].as_str().unwrap();
    assert!(
        text.contains(&format!("{} MiB", limits.max_mesh_bytes >> 20)),
        "{text}"
    );
    assert!(
        text.contains(&format!("body {} MiB", graspkit_service::MAX_BODY >> 20)),
        "{text}"
    );
    for status in ["400", "401", "413", "415", "422", "503"] {
        let r = &doc["paths"]["/select"]["post"]["responses"][status];
        assert!(!r.is_null(), "{status} is not documented");
    }
}
