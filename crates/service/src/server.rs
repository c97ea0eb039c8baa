//! The accept loop: HTTP/1.1 connections served by hyper with a header-read timeout and a
//! cap on open connections, stopped by SIGINT or SIGTERM after the requests in flight.
//! Written out (rather than `axum::serve`) because axum's loop sets no timer, so a client
//! that connects and sends nothing held its connection forever.

use crate::ServeOptions;
use axum::Router;
use graspkit::{Error, ErrorKind};
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// Longest the server waits for requests in flight once told to stop.
const DRAIN: Duration = Duration::from_secs(30);

/// How request logs are written to stderr (one line per request).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LogFormat {
    Text,
    Json,
    /// No request logs.
    Off,
}

impl LogFormat {
    pub const ALL: [LogFormat; 3] = [LogFormat::Text, LogFormat::Json, LogFormat::Off];
}

/// Where and on how many threads [`run`] serves.
#[derive(Clone, Debug)]
pub struct Listen {
    /// `HOST:PORT`; port 0 picks a free one (the address is printed).
    pub address: String,
    /// Runtime worker threads (None: one per core).
    pub threads: Option<usize>,
    pub logs: LogFormat,
}

/// Starts a runtime, binds `listen.address` and serves `app` (a [`crate::guarded`]
/// router) until SIGINT or SIGTERM (blocking). Prints, as `who`, the bound address to
/// stderr and a warning when it is reachable from other hosts without a token. A bad
/// address is bad input; a runtime or socket failure is internal.
pub fn run(listen: &Listen, who: &str, app: Router, options: &ServeOptions) -> Result<(), Error> {
    let internal =
        |what: &str, e: std::io::Error| Error::new(ErrorKind::Internal, format!("{what}: {e}"));
    let mut rt = tokio::runtime::Builder::new_multi_thread();
    if let Some(t) = listen.threads {
        rt.worker_threads(t);
    }
    let rt = rt
        .enable_all()
        .build()
        .map_err(|e| internal("cannot start the runtime", e))?;
    rt.block_on(async {
        let listener = tokio::net::TcpListener::bind(&listen.address)
            .await
            .map_err(|e| Error::bad_input(format!("--listen {}: {e}", listen.address)))?;
        let addr = listener
            .local_addr()
            .map_err(|e| internal("the listening socket", e))?;
        eprintln!("{who}: listening on http://{addr}");
        if !addr.ip().is_loopback() && options.token.is_none() {
            eprintln!(
                "{who}: warning: listening beyond this machine without --token-file; any host that reaches {addr} can query the database"
            );
        }
        init_logs(listen.logs);
        serve(listener, app, options)
            .await
            .map_err(|e| internal("the server failed", e))?;
        eprintln!("{who}: stopped");
        Ok(())
    })
}

fn init_logs(format: LogFormat) {
    let builder = tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_target(false)
        .with_ansi(false);
    // A second subscriber (tests calling serve twice) is harmless: the first stays.
    let _ = match format {
        LogFormat::Text => builder.try_init(),
        LogFormat::Json => builder.json().try_init(),
        LogFormat::Off => Ok(()),
    };
}

/// Serves `app` on `listener` until SIGINT or SIGTERM, then finishes in-flight requests
/// (up to 30 s), with the connection limits of `options`.
pub async fn serve(
    listener: tokio::net::TcpListener,
    app: Router,
    options: &ServeOptions,
) -> std::io::Result<()> {
    let header_timeout = options.header_timeout;
    let permits = Arc::new(Semaphore::new(options.max_connections.max(1)));
    let graceful = GracefulShutdown::new();
    let mut stop = std::pin::pin!(shutdown_signal());
    loop {
        let permit = tokio::select! {
            p = permits.clone().acquire_owned() => match p {
                Ok(p) => p,
                Err(_) => break,
            },
            _ = &mut stop => break,
        };
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                Err(e) => {
                    // Out of file descriptors and the like: pass, and retry shortly.
                    tracing::warn!(error = %e, "accept failed");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            _ = &mut stop => break,
        };
        let connection = hyper::server::conn::http1::Builder::new()
            .timer(TokioTimer::new())
            .header_read_timeout(header_timeout)
            .serve_connection(TokioIo::new(stream), TowerToHyperService::new(app.clone()));
        let connection = graceful.watch(connection);
        tokio::spawn(async move {
            // A client that goes away mid-request is its own business.
            let _ = connection.await;
            drop(permit);
        });
    }
    drop(listener);
    tokio::select! {
        _ = graceful.shutdown() => {}
        _ = tokio::time::sleep(DRAIN) => {}
    }
    Ok(())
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
