//! The selection service: `POST /select`, `GET /objects`, `GET /health` over the grasp
//! database and one selection configuration (axum on tokio). The API is described in
//! `docs/openapi.yaml`. Requests run concurrently: database reads share one connection
//! behind a mutex (an object's 150 grasps read in under a millisecond), the selection
//! itself runs on tokio's blocking pool. Malformed or oversized requests get a 4xx and a
//! JSON `{"error": ...}`; SIGINT or SIGTERM stops the server after in-flight requests.

use axum::extract::rejection::JsonRejection;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use graspkit_database::{DbError, GraspDb};
use graspkit_gripper::Gripper;
use graspkit_selection::{Request, Scene, SceneFile, SelectConfig, Selection, Selector, Verdict};
use graspkit_spatial::{PoseJson, QuatXyzw, Xyz};
use parry3d_f64::math::Pose;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// Largest request body accepted (bytes): a scene with a few hundred obstacles fits.
pub const MAX_BODY: usize = 1 << 20;

/// Resolves a gripper name (built-in or URDF) to its model.
pub type GripperFinder = Box<dyn Fn(&str) -> Result<Gripper, String> + Send + Sync>;

/// What the server shares between requests.
pub struct AppState {
    pub db: Mutex<GraspDb>,
    pub config: SelectConfig,
    pub config_name: String,
    pub config_dir: PathBuf,
    /// Selectors per gripper name, built on first use.
    selectors: Mutex<HashMap<String, Arc<Selector>>>,
    find_gripper: GripperFinder,
}

impl AppState {
    pub fn new(
        db: GraspDb,
        config: SelectConfig,
        config_name: String,
        config_dir: PathBuf,
        find_gripper: GripperFinder,
    ) -> AppState {
        AppState {
            db: Mutex::new(db),
            config,
            config_name,
            config_dir,
            selectors: Mutex::new(HashMap::new()),
            find_gripper,
        }
    }

    fn selector(&self, gripper: &str) -> Result<Arc<Selector>, ApiError> {
        let mut cache = self.selectors.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(s) = cache.get(gripper) {
            return Ok(s.clone());
        }
        let g = (self.find_gripper)(gripper).map_err(ApiError::bad)?;
        let s = Selector::new(&self.config_name, &self.config, g, &self.config_dir)
            .map_err(|e| ApiError::bad(e.to_string()))?;
        let s = Arc::new(s);
        cache.insert(gripper.to_string(), s.clone());
        Ok(s)
    }
}

/// An error answered as `{"error": message}` with a status.
pub struct ApiError {
    status: StatusCode,
    message: String,
}

impl ApiError {
    fn bad(message: impl Into<String>) -> ApiError {
        ApiError {
            status: StatusCode::BAD_REQUEST,
            message: message.into(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status, Json(json!({"error": self.message}))).into_response()
    }
}

impl From<DbError> for ApiError {
    fn from(e: DbError) -> ApiError {
        let status = match e {
            DbError::NoObject { .. } => StatusCode::NOT_FOUND,
            DbError::Sqlite { .. } => StatusCode::INTERNAL_SERVER_ERROR,
            _ => StatusCode::BAD_REQUEST,
        };
        ApiError {
            status,
            message: e.to_string(),
        }
    }
}

/// `POST /select` body.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SelectRequest {
    pub object: String,
    /// `X_BO`.
    pub object_pose: PoseJson,
    #[serde(default)]
    pub scene: Option<SceneFile>,
    #[serde(default)]
    pub reference_pose: Option<PoseJson>,
    #[serde(default)]
    pub gripper: Option<String>,
    #[serde(default = "five")]
    pub top: usize,
}

fn five() -> usize {
    5
}

fn to_pose(p: &PoseJson, what: &str) -> Result<Pose, String> {
    if !p.position.is_finite() {
        return Err(format!("{what}.position must be finite"));
    }
    let q = p
        .orientation
        .to_unit()
        .map_err(|m| format!("{what}.orientation: {m}"))?;
    Ok(Pose::from_parts(p.position.into(), q))
}

fn pose_json(X: &Pose) -> Value {
    json!({"position": Xyz::from(X.translation), "orientation": QuatXyzw::from(X.rotation)})
}

/// The JSON answer for a selection (shared with `graspkit select --json`).
pub fn selection_json(
    object: &str,
    gripper: &str,
    candidates: usize,
    micros: f64,
    sel: &Selection,
) -> Value {
    let ranked: Vec<Value> = sel
        .ranked
        .iter()
        .map(|r| {
            let (status, detail) = match &r.verdict {
                Verdict::Feasible { arm_joints } => ("feasible", json!({"arm_joints": arm_joints})),
                Verdict::Rejected { filter, reason } => {
                    ("rejected", json!({"filter": filter, "reason": reason}))
                }
                Verdict::NotEvaluated => ("not_evaluated", json!({})),
            };
            let contributions: serde_json::Map<String, Value> = r
                .contributions
                .iter()
                .map(|(n, v)| (n.to_string(), json!(v)))
                .collect();
            json!({
                "grasp_id": r.grasp_id,
                "cost": r.cost,
                "contributions": contributions,
                "grasp_pose": pose_json(&r.X_BG),
                "status": status,
                "detail": detail,
            })
        })
        .collect();
    json!({
        "object": object,
        "gripper": gripper,
        "best": sel.best().map(|r| r.grasp_id),
        "reference_pose": pose_json(&sel.reference),
        "candidates": candidates,
        "micros": micros,
        "ranked": ranked,
    })
}

async fn health() -> Json<Value> {
    Json(json!({"status": "ok"}))
}

async fn objects(State(state): State<Arc<AppState>>) -> Result<Json<Value>, ApiError> {
    let list = state
        .db
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .objects()?;
    Ok(Json(json!(list.iter().map(|o| json!({
        "name": o.name,
        "mesh": o.mesh,
        "grippers": o.grippers.iter().map(|(g, n, a, r)| json!({"gripper": g, "grasps": n, "accepted": a, "rejected": r})).collect::<Vec<_>>(),
    })).collect::<Vec<_>>())))
}

async fn select(
    State(state): State<Arc<AppState>>,
    body: Result<Json<SelectRequest>, JsonRejection>,
) -> Result<Json<Value>, ApiError> {
    let Json(req) = body.map_err(|e| ApiError {
        status: e.status(),
        message: e.body_text(),
    })?;
    let X_BO = to_pose(&req.object_pose, "object_pose").map_err(ApiError::bad)?;
    let reference = req
        .reference_pose
        .as_ref()
        .map(|p| to_pose(p, "reference_pose"))
        .transpose()
        .map_err(ApiError::bad)?;
    let (gripper, grasps) = {
        let db = state.db.lock().unwrap_or_else(|p| p.into_inner());
        let gripper = match &req.gripper {
            Some(g) => g.clone(),
            None => db.export(&req.object, None)?.gripper.name,
        };
        let grasps: Vec<_> = db
            .grasps(&req.object, Some(&gripper), false)?
            .into_iter()
            .map(|s| s.record)
            .collect();
        (gripper, grasps)
    };
    let selector = state.selector(&gripper)?;
    let scene = match &req.scene {
        Some(f) => {
            Scene::build(f, &state.config_dir).map_err(|e| ApiError::bad(format!("scene: {e}")))?
        }
        None => Scene::empty(),
    };
    let object = req.object.clone();
    let top = req.top;
    let answer = tokio::task::spawn_blocking(move || {
        let start = std::time::Instant::now();
        let sel = selector.select(&Request {
            grasps: &grasps,
            X_BO,
            reference,
            scene: &scene,
            top,
        });
        let micros = start.elapsed().as_secs_f64() * 1e6;
        selection_json(&object, &gripper, grasps.len(), micros, &sel)
    })
    .await
    .map_err(|e| ApiError {
        status: StatusCode::INTERNAL_SERVER_ERROR,
        message: format!("selection failed: {e}"),
    })?;
    Ok(Json(answer))
}

/// The router (for tests and for [`serve`]).
pub fn router(state: Arc<AppState>) -> Router {
    Router::new()
        .route("/health", get(health))
        .route("/objects", get(objects))
        .route("/select", post(select))
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .with_state(state)
}

/// Serves on `listener` until SIGINT or SIGTERM, then finishes in-flight requests.
pub async fn serve(listener: tokio::net::TcpListener, state: Arc<AppState>) -> std::io::Result<()> {
    axum::serve(listener, router(state))
        .with_graceful_shutdown(shutdown_signal())
        .await
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
}
