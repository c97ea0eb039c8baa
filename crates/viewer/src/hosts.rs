//! The loopback-host check: a viewer bound to loopback answers only requests addressed to
//! a loopback name. A web page the user visits can make the browser send requests to
//! 127.0.0.1 under its own host name (DNS rebinding); those carry that name in `Host`
//! and are refused here, so no other site can read or review the grasps.

use axum::extract::Request;
use axum::http::{StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use graspkit_service::ApiError;

/// Whether `host` (a `Host` header: name or address, optional port) names this machine's
/// loopback.
pub(crate) fn is_loopback_host(host: &str) -> bool {
    let name = if let Some(rest) = host.strip_prefix('[') {
        // [v6]:port
        match rest.split_once(']') {
            Some((addr, tail)) if tail.is_empty() || tail.starts_with(':') => addr,
            _ => return false,
        }
    } else {
        host.rsplit_once(':').map_or(host, |(n, _)| n)
    };
    name.eq_ignore_ascii_case("localhost")
        || name
            .parse::<std::net::IpAddr>()
            .is_ok_and(|ip| ip.is_loopback())
}

pub(crate) async fn loopback_host(req: Request, next: Next) -> Response {
    let host = req
        .headers()
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .unwrap_or("");
    if is_loopback_host(host) {
        next.run(req).await
    } else {
        ApiError::new(
            StatusCode::MISDIRECTED_REQUEST,
            "this viewer answers requests to localhost only (start it with --listen 0.0.0.0:PORT and --token-file to reach it from other hosts)",
        )
        .into_response()
    }
}

#[cfg(test)]
mod tests {
    use super::is_loopback_host;

    #[test]
    fn loopback_names_pass_and_others_do_not() {
        for h in [
            "localhost",
            "localhost:8090",
            "LOCALHOST:1",
            "127.0.0.1",
            "127.0.0.1:8090",
            "127.8.9.1:80",
            "[::1]:8090",
            "[::1]",
        ] {
            assert!(is_loopback_host(h), "{h}");
        }
        for h in [
            "",
            "evil.example:8090",
            "localhost.evil.example",
            "10.0.0.1:8090",
            "[::2]:80",
            "[::1]x",
            "127.0.0.1.nip.io:8090",
        ] {
            assert!(!is_loopback_host(h), "{h}");
        }
    }
}
