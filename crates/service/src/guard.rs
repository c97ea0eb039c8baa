//! What every request passes through before its handler: a request id, the bearer-token
//! check, the per-request time budget, and one structured log line with the outcome.

use crate::ApiError;
use axum::extract::{Request, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Shortest token accepted: shorter ones can be guessed.
pub const MIN_TOKEN_BYTES: usize = 16;

/// How the server guards its endpoints.
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// Clients must send `Authorization: Bearer <token>` (except to `GET /health`).
    pub token: Option<Token>,
    /// Longest a request may take, reading its body included; past it the client gets a
    /// 503 and the work's result is dropped.
    pub time_budget: Duration,
    /// Longest a client may take to send a request's headers (and to start the next
    /// request on a kept-alive connection); then the connection is closed.
    pub header_timeout: Duration,
    /// Most connections open at once; more wait in the kernel's accept queue.
    pub max_connections: usize,
    /// Paths answered without the token: `GET /health`, and for the viewer its page and
    /// script (they hold no data; the data endpoints they call need the token).
    pub open_paths: &'static [&'static str],
}

impl Default for ServeOptions {
    /// No token, a 10 s budget, 10 s for headers, 1024 connections, `/health` open.
    fn default() -> Self {
        ServeOptions {
            token: None,
            time_budget: Duration::from_secs(10),
            header_timeout: Duration::from_secs(10),
            max_connections: 1024,
            open_paths: &["/health"],
        }
    }
}

/// A bearer token, compared in constant time.
#[derive(Clone)]
pub struct Token(Vec<u8>);

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(…)")
    }
}

/// Why a token was refused.
#[derive(Debug, thiserror::Error)]
pub enum TokenError {
    #[error("a token must be at least {MIN_TOKEN_BYTES} characters without spaces")]
    Weak,
    /// The token file could not be read (the cause names the file).
    #[error(transparent)]
    Unreadable(graspkit::Error),
    #[error("{}: {source}", path.display())]
    InFile {
        path: std::path::PathBuf,
        source: Box<TokenError>,
    },
}

impl Token {
    /// The token in `text` (surrounding white space removed), at least
    /// [`MIN_TOKEN_BYTES`] long.
    pub fn new(text: &str) -> Result<Token, TokenError> {
        let t = text.trim();
        if t.len() < MIN_TOKEN_BYTES || t.chars().any(char::is_whitespace) {
            return Err(TokenError::Weak);
        }
        Ok(Token(t.as_bytes().to_vec()))
    }

    /// Reads the token from `path` (the first line); the error names the file.
    pub fn from_file(path: &Path) -> Result<Token, TokenError> {
        let text = graspkit::error::read_text(path).map_err(TokenError::Unreadable)?;
        Token::new(text.lines().next().unwrap_or("")).map_err(|e| TokenError::InFile {
            path: path.to_path_buf(),
            source: Box::new(e),
        })
    }

    /// The token of `--token-file FILE` when given (the error names the flag and file).
    pub fn from_flag(path: Option<&Path>) -> Result<Option<Token>, graspkit::Error> {
        path.map(Token::from_file)
            .transpose()
            .map_err(|e| graspkit::Error::bad_input(format!("--token-file {e}")))
    }

    /// Whether an `Authorization` header value carries this token. The comparison takes
    /// the same time wherever the first difference lies.
    fn admits(&self, authorization: Option<&HeaderValue>) -> bool {
        use subtle::ConstantTimeEq;
        let Some(given) = authorization
            .and_then(|v| v.as_bytes().strip_prefix(b"Bearer "))
            .map(<[u8]>::trim_ascii)
        else {
            return false;
        };
        given.ct_eq(&self.0).into()
    }
}

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// The client's `x-request-id` when it is a short plain token, else a new one.
fn request_id(req: &Request) -> String {
    req.headers()
        .get("x-request-id")
        .and_then(|v| v.to_str().ok())
        .filter(|v| {
            !v.is_empty()
                && v.len() <= 64
                && v.bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b"-_.:".contains(&b))
        })
        .map(str::to_string)
        .unwrap_or_else(|| format!("r{}", NEXT_ID.fetch_add(1, Ordering::Relaxed)))
}

/// `router` behind [`guard`] with `options`: what every server of graspkit's answers
/// through.
pub fn guarded(router: axum::Router, options: ServeOptions) -> axum::Router {
    router.layer(axum::middleware::from_fn_with_state(
        Arc::new(options),
        guard,
    ))
}

/// The middleware: id, token, budget, log.
async fn guard(State(options): State<Arc<ServeOptions>>, req: Request, next: Next) -> Response {
    let start = Instant::now();
    let id = request_id(&req);
    let method = req.method().clone();
    let path = req.uri().path().to_string();
    let open = options.open_paths.contains(&path.as_str());
    let mut response = match &options.token {
        Some(t) if !open && !t.admits(req.headers().get(header::AUTHORIZATION)) => {
            let mut r = ApiError::new(
                StatusCode::UNAUTHORIZED,
                "missing or wrong bearer token (send Authorization: Bearer <token>)",
            )
            .into_response();
            r.headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
            r
        }
        _ => match tokio::time::timeout(options.time_budget, next.run(req)).await {
            Ok(r) => r,
            Err(_) => ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                format!(
                    "the request took longer than this service's budget of {} s",
                    options.time_budget.as_secs_f64()
                ),
            )
            .into_response(),
        },
    };
    if let Ok(v) = HeaderValue::from_str(&id) {
        response.headers_mut().insert("x-request-id", v);
    }
    let status = response.status().as_u16();
    let micros = start.elapsed().as_micros() as u64;
    if status >= 500 {
        tracing::warn!(request_id = %id, %method, %path, status, micros, "request");
    } else {
        tracing::info!(request_id = %id, %method, %path, status, micros, "request");
    }
    response
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_must_be_long_and_match_exactly() {
        assert!(Token::new("short").is_err());
        assert!(Token::new("has a space in the middle").is_err());
        let t = Token::new("  0123456789abcdef\n").unwrap();
        let h = |s: &str| HeaderValue::from_str(s).unwrap();
        assert!(t.admits(Some(&h("Bearer 0123456789abcdef"))));
        assert!(!t.admits(Some(&h("Bearer 0123456789abcdeX"))));
        assert!(!t.admits(Some(&h("Bearer 0123456789abcdef0"))));
        assert!(!t.admits(Some(&h("Basic 0123456789abcdef"))));
        assert!(!t.admits(None));
        assert_eq!(format!("{t:?}"), "Token(…)");
    }
}
