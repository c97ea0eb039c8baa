//! The grasp viewer (`graspkit view`): one page (HTML and a script with three.js bundled
//! by esbuild from `web/`, both compiled into the binary, no CDN) and the JSON API it
//! calls, over a [`graspkit::view::Viewer`]. Served by the selection service's HTTP stack
//! ([`graspkit_service::run`]): the same guard (bearer token, time budget, request log),
//! the same accept loop.
//!
//! | method and path | answer |
//! |---|---|
//! | `GET /` , `GET /viewer.js` | the page (open without a token: it holds no data) |
//! | `GET /health` | `{"status": "ok"}` |
//! | `GET /api/info` | [`graspkit::view::ViewerInfo`] |
//! | `GET /api/objects/{object}/grasps` | [`graspkit::view::ObjectGrasps`] |
//! | `GET /api/objects/{object}/mesh` | [`graspkit::view::ObjectMesh`] |
//! | `GET /api/objects/{object}/grasps/{id}` | [`graspkit::view::GraspDetail`] |
//! | `POST /api/grasps/{id}/review` `{"review": "accepted", "reason": "…"}` | [`graspkit::view::ReviewChange`] |
//! | `GET /api/replays/{index}` | [`graspkit::view::ReplayView`] |
//!
//! A page on another web site cannot use a viewer on loopback: requests must name a
//! loopback host (`Host: localhost:…`, DNS rebinding is refused) and writes carry a JSON
//! body, which a cross-origin form cannot send without a preflight this server never
//! grants.

mod hosts;

use axum::extract::rejection::{JsonRejection, PathRejection};
use axum::extract::{DefaultBodyLimit, Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use graspkit::view::{
    GraspDetail, ObjectGrasps, ObjectMesh, ReplayView, Review, ReviewChange, Viewer, ViewerInfo,
};
use graspkit_service::{ApiError, ServeOptions, blocking, guarded, health, json_body};
use serde::Deserialize;
use std::sync::Arc;

/// The page and its script, built by `web/build.mjs` (`npm run build` in `web/`).
pub const INDEX_HTML: &str = include_str!("../assets/index.html");
pub const VIEWER_JS: &str = include_str!("../assets/viewer.js");

/// Paths answered without the token.
pub const OPEN_PATHS: &[&str] = &["/", "/viewer.js", "/health"];

/// Largest request body (a review is tens of bytes).
const MAX_BODY: usize = 4 << 10;

/// `POST /api/grasps/{id}/review`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReviewBody {
    pub review: Review,
    /// Why (at most 200 characters on one line).
    #[serde(default)]
    pub reason: Option<String>,
}

type Shared = State<Arc<Viewer>>;

/// A path parameter, or the extractor's refusal as a JSON error (an id that is no number).
fn param<T>(p: Result<Path<T>, PathRejection>) -> Result<T, ApiError> {
    p.map(|Path(t)| t)
        .map_err(|e| ApiError::new(e.status(), e.body_text()))
}

fn page(content_type: &'static str, body: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, content_type),
            (header::CACHE_CONTROL, "no-cache"),
            (header::X_CONTENT_TYPE_OPTIONS, "nosniff"),
            (
                header::CONTENT_SECURITY_POLICY,
                "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:",
            ),
        ],
        body,
    )
        .into_response()
}

async fn index() -> Response {
    page("text/html; charset=utf-8", INDEX_HTML)
}

async fn script() -> Response {
    page("text/javascript; charset=utf-8", VIEWER_JS)
}

async fn info(State(v): Shared) -> Result<Json<ViewerInfo>, ApiError> {
    blocking(move || v.info()).await.map(Json)
}

async fn grasps(
    State(v): Shared,
    object: Result<Path<String>, PathRejection>,
) -> Result<Json<ObjectGrasps>, ApiError> {
    let object = param(object)?;
    blocking(move || v.grasps(&object)).await.map(Json)
}

async fn mesh(
    State(v): Shared,
    object: Result<Path<String>, PathRejection>,
) -> Result<Json<ObjectMesh>, ApiError> {
    let object = param(object)?;
    blocking(move || v.mesh(&object)).await.map(Json)
}

async fn grasp(
    State(v): Shared,
    at: Result<Path<(String, i64)>, PathRejection>,
) -> Result<Json<GraspDetail>, ApiError> {
    let (object, id) = param(at)?;
    blocking(move || v.grasp(&object, id)).await.map(Json)
}

async fn review(
    State(v): Shared,
    id: Result<Path<i64>, PathRejection>,
    body: Result<Json<ReviewBody>, JsonRejection>,
) -> Result<Json<ReviewChange>, ApiError> {
    let id = param(id)?;
    let body = json_body(body)?;
    blocking(move || v.review(id, body.review, body.reason.as_deref()))
        .await
        .map(Json)
}

async fn replay(
    State(v): Shared,
    index: Result<Path<usize>, PathRejection>,
) -> Result<Response, ApiError> {
    let index = param(index)?;
    blocking(move || {
        let r: &ReplayView = v.replay(index)?;
        Ok(Json(r).into_response())
    })
    .await
}

async fn not_found() -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        "no such page: the viewer is at /, its API under /api (GET /api/info)",
    )
}

async fn method_not_allowed() -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        "method not allowed: the API reads with GET and writes reviews with POST",
    )
}

/// Whether `listen` (`HOST:PORT`) binds a loopback address (or names `localhost`): then
/// only loopback-addressed requests are answered.
pub fn listens_on_loopback(listen: &str) -> bool {
    hosts::is_loopback_host(listen)
}

/// The viewer's router behind the service's guard (with [`OPEN_PATHS`] open) and, when
/// `loopback_only`, the loopback-host check.
pub fn router(viewer: Arc<Viewer>, options: ServeOptions, loopback_only: bool) -> Router {
    let app = Router::new()
        .route("/", get(index))
        .route("/viewer.js", get(script))
        .route("/health", get(health))
        .route("/api/info", get(info))
        .route("/api/objects/{object}/grasps", get(grasps))
        .route("/api/objects/{object}/mesh", get(mesh))
        .route("/api/objects/{object}/grasps/{id}", get(grasp))
        .route("/api/grasps/{id}/review", post(review))
        .route("/api/replays/{index}", get(replay))
        .method_not_allowed_fallback(method_not_allowed)
        .fallback(not_found)
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .with_state(viewer);
    let app = if loopback_only {
        app.layer(axum::middleware::from_fn(hosts::loopback_host))
    } else {
        app
    };
    guarded(
        app,
        ServeOptions {
            open_paths: OPEN_PATHS,
            ..options
        },
    )
}
