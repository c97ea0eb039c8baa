//! The selection service: `POST /select`, `GET /objects`, `GET /health` over one
//! [`SelectionService`] (a grasp database and a selection configuration), on axum and
//! tokio. The API is described in `docs/openapi.yaml`, the threat model in
//! `docs/security.md`; the answers are the application crate's reports, serialized as
//! they are for `graspkit select --json`. What a request may read is the service's
//! [`graspkit::access::Access`] (the operator's mesh folder and grippers). Each selection
//! (database read, scene meshes, IK and collision checks) runs on tokio's blocking pool,
//! never on the async executor. Every request passes [`guard`]: a request id, an optional
//! bearer token, a time budget and a log line. Every refusal is a 4xx (or 503) with a
//! JSON `{"error": ...}`; SIGINT or SIGTERM stops the server after in-flight requests.

mod guard;
mod server;
pub use guard::{MIN_TOKEN_BYTES, ServeOptions, Token, TokenError, guarded};
pub use server::{Listen, LogFormat, run, serve};

use axum::extract::rejection::JsonRejection;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use graspkit::db::ObjectListing;
use graspkit::select::{SelectRequest, SelectionReport, SelectionService};
use graspkit::{Error, ErrorKind};
use serde::Serialize;
use std::sync::Arc;

/// Largest request body accepted (bytes): a scene with a few hundred obstacles fits.
pub const MAX_BODY: usize = 1 << 20;

/// The body of every error answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ErrorBody {
    pub error: String,
}

/// `GET /health`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Health {
    pub status: &'static str,
}

/// An error answered as `{"error": message}` with a status.
pub struct ApiError {
    status: StatusCode,
    message: String,
}

impl ApiError {
    pub fn new(status: StatusCode, message: impl Into<String>) -> ApiError {
        ApiError {
            status,
            message: message.into(),
        }
    }
}

/// The HTTP status of an application error: the one place that decides it.
pub fn status_of(kind: ErrorKind) -> StatusCode {
    match kind {
        ErrorKind::BadInput => StatusCode::BAD_REQUEST,
        ErrorKind::NotFound => StatusCode::NOT_FOUND,
        ErrorKind::CorruptData | ErrorKind::Io | ErrorKind::Internal => {
            StatusCode::INTERNAL_SERVER_ERROR
        }
    }
}

impl From<Error> for ApiError {
    fn from(e: Error) -> ApiError {
        ApiError {
            status: status_of(e.kind()),
            message: e.to_string(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (
            self.status,
            Json(ErrorBody {
                error: self.message,
            }),
        )
            .into_response()
    }
}

/// Runs `f` on the blocking pool.
pub async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, Error> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|e| ApiError {
            status: StatusCode::INTERNAL_SERVER_ERROR,
            message: format!("request failed: {e}"),
        })?
        .map_err(ApiError::from)
}

async fn objects(
    State(service): State<Arc<SelectionService>>,
) -> Result<Json<Vec<ObjectListing>>, ApiError> {
    blocking(move || service.with_db(graspkit::db::list))
        .await
        .map(Json)
}

async fn select(
    State(service): State<Arc<SelectionService>>,
    body: Result<Json<SelectRequest>, JsonRejection>,
) -> Result<Json<SelectionReport>, ApiError> {
    let req = json_body(body)?;
    blocking(move || service.select(&req, None)).await.map(Json)
}

/// A wrong method on a known path: 405 with a JSON error, like every other refusal.
async fn method_not_allowed() -> ApiError {
    ApiError {
        status: StatusCode::METHOD_NOT_ALLOWED,
        message: "method not allowed: GET /health, GET /objects, POST /select".into(),
    }
}

/// An unknown path: 404 with a JSON error.
async fn not_found() -> ApiError {
    ApiError {
        status: StatusCode::NOT_FOUND,
        message: "no such endpoint: GET /health, GET /objects, POST /select".into(),
    }
}

/// `GET /health`: the server is up.
pub async fn health() -> Json<Health> {
    Json(Health { status: "ok" })
}

/// A JSON body, or the extractor's refusal as an [`ApiError`] with its status.
pub fn json_body<T>(body: Result<Json<T>, JsonRejection>) -> Result<T, ApiError> {
    body.map(|Json(t)| t).map_err(|e| ApiError {
        status: e.status(),
        message: e.body_text(),
    })
}

/// The selection service's router, guarded (for tests and for [`serve`]).
pub fn router(service: Arc<SelectionService>, options: ServeOptions) -> Router {
    let app = Router::new()
        .route("/health", get(health))
        .route("/objects", get(objects))
        .route("/select", post(select))
        .method_not_allowed_fallback(method_not_allowed)
        .fallback(not_found)
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .with_state(service);
    guarded(app, options)
}
