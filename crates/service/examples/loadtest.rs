//! A load and fault test of a running `graspkit serve` over loopback (issue 13): good
//! `POST /select` requests at a fixed rate (open loop: a slow answer does not delay the
//! next request) while a share of clients misbehave — disconnect mid-request, send their
//! body a byte at a time, send garbage, or connect and say nothing. Prints the latency
//! percentiles of the good requests, their errors, and what the misbehaving clients got.
//!
//! `cargo run --release -p graspkit-service --example loadtest -- ADDR REQUEST.json
//! [RATE] [SECONDS] [MISBEHAVING_SHARE]`; `scripts/loadtest.sh` sets everything up.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;
use tokio::sync::Mutex;

#[derive(Default)]
struct Tally {
    latencies_us: Mutex<Vec<u64>>,
    good_errors: AtomicU64,
    wrong_answers: AtomicU64,
    misbehaved: AtomicU64,
    misbehaved_answered_4xx: AtomicU64,
}

fn request(addr: &str, body: &[u8]) -> Vec<u8> {
    let mut r = format!(
        "POST /select HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    )
    .into_bytes();
    r.extend_from_slice(body);
    r
}

/// Sends `bytes`, reads the whole answer; (status, body).
async fn exchange(addr: &str, bytes: &[u8]) -> std::io::Result<(u16, String)> {
    let mut s = TcpStream::connect(addr).await?;
    s.write_all(bytes).await?;
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).await?;
    let text = String::from_utf8_lossy(&raw);
    let status = text
        .split_whitespace()
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    let body = text
        .split_once("\r\n\r\n")
        .map_or("", |(_, b)| b)
        .to_string();
    Ok((status, body))
}

/// The `best` field of an answer, as text.
fn best(body: &str) -> Option<String> {
    let at = body.find("\"best\":")? + 7;
    Some(body[at..].split([',', '}']).next()?.trim().to_string())
}

async fn good(addr: Arc<String>, req: Arc<Vec<u8>>, expected: Arc<String>, tally: Arc<Tally>) {
    let start = Instant::now();
    match exchange(&addr, &req).await {
        Ok((200, body)) => {
            let us = start.elapsed().as_micros() as u64;
            tally.latencies_us.lock().await.push(us);
            if best(&body).as_deref() != Some(expected.as_str()) {
                tally.wrong_answers.fetch_add(1, Ordering::Relaxed);
            }
        }
        _ => {
            tally.good_errors.fetch_add(1, Ordering::Relaxed);
        }
    }
}

async fn misbehave(kind: u64, addr: Arc<String>, req: Arc<Vec<u8>>, tally: Arc<Tally>) {
    tally.misbehaved.fetch_add(1, Ordering::Relaxed);
    let Ok(mut s) = TcpStream::connect(addr.as_str()).await else {
        return;
    };
    match kind % 4 {
        // Half the request, then gone.
        0 => {
            let _ = s.write_all(&req[..req.len() / 2]).await;
        }
        // The body a byte every 50 ms for a second, then gone.
        1 => {
            let head = req.iter().position(|&b| b == b'{').unwrap_or(req.len());
            let _ = s.write_all(&req[..head]).await;
            for b in &req[head..req.len().min(head + 20)] {
                if s.write_all(&[*b]).await.is_err() {
                    break;
                }
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        }
        // Garbage that is HTTP: a 4xx is expected.
        2 => {
            let body = b"{\"object\": [[[[";
            if let Ok((code, _)) = exchange(&addr, &request(&addr, body)).await
                && (400..500).contains(&code)
            {
                tally
                    .misbehaved_answered_4xx
                    .fetch_add(1, Ordering::Relaxed);
            }
        }
        // Connect and say nothing for two seconds.
        _ => tokio::time::sleep(Duration::from_secs(2)).await,
    }
}

fn percentile(sorted: &[u64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i] as f64 / 1000.0
}

#[tokio::main]
async fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        eprintln!("usage: loadtest ADDR REQUEST.json [RATE] [SECONDS] [MISBEHAVING_SHARE]");
        std::process::exit(2);
    }
    let addr = Arc::new(args[1].clone());
    let body = std::fs::read(&args[2]).expect("the request file");
    let rate: f64 = args.get(3).map_or(500.0, |a| a.parse().expect("RATE"));
    let seconds: f64 = args.get(4).map_or(60.0, |a| a.parse().expect("SECONDS"));
    let share: f64 = args.get(5).map_or(0.1, |a| a.parse().expect("SHARE"));
    let req = Arc::new(request(&addr, &body));
    let (code, first) = exchange(&addr, &req).await.expect("the server answers");
    assert_eq!(code, 200, "the first request failed: {first}");
    let expected = Arc::new(best(&first).expect("a best field"));
    let tally = Arc::new(Tally::default());
    let period = Duration::from_secs_f64(1.0 / rate);
    let total = (rate * seconds) as u64;
    let every = if share > 0.0 {
        (1.0 / share).round() as u64
    } else {
        u64::MAX
    };
    let mut tick = tokio::time::interval(period);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Burst);
    let start = Instant::now();
    let mut tasks = tokio::task::JoinSet::new();
    for i in 0..total {
        tick.tick().await;
        if i % every == every - 1 {
            tasks.spawn(misbehave(
                i / every,
                addr.clone(),
                req.clone(),
                tally.clone(),
            ));
        } else {
            tasks.spawn(good(
                addr.clone(),
                req.clone(),
                expected.clone(),
                tally.clone(),
            ));
        }
    }
    let sending = start.elapsed().as_secs_f64();
    while tasks.join_next().await.is_some() {}
    let wall = start.elapsed().as_secs_f64();
    let mut l = tally.latencies_us.lock().await.clone();
    l.sort_unstable();
    let good_sent = total - tally.misbehaved.load(Ordering::Relaxed);
    println!(
        "sent {total} requests in {sending:.1} s ({:.0}/s; all done after {wall:.1} s): {good_sent} good, {} misbehaving",
        total as f64 / sending,
        tally.misbehaved.load(Ordering::Relaxed)
    );
    println!(
        "good: {} answered 200, {} errors, {} wrong answers; latency ms p50 {:.2} p90 {:.2} p99 {:.2} max {:.2}",
        l.len(),
        tally.good_errors.load(Ordering::Relaxed),
        tally.wrong_answers.load(Ordering::Relaxed),
        percentile(&l, 0.5),
        percentile(&l, 0.9),
        percentile(&l, 0.99),
        percentile(&l, 1.0)
    );
    println!(
        "misbehaving garbage senders answered 4xx: {}",
        tally.misbehaved_answered_4xx.load(Ordering::Relaxed)
    );
    let failed =
        tally.good_errors.load(Ordering::Relaxed) + tally.wrong_answers.load(Ordering::Relaxed);
    std::process::exit(if failed == 0 { 0 } else { 1 });
}
