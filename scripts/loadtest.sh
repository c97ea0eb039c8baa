#!/usr/bin/env bash
# Load and fault test of `graspkit serve` on loopback (issue 13, docs/security.md):
# 150 stored grasps, RATE good requests/s for SECONDS while a share of clients misbehave
# and `db import` rewrites another object's grasps every second; threads, file
# descriptors and memory of the server are read before and after.
# Usage: scripts/loadtest.sh [RATE] [SECONDS] [MISBEHAVING_SHARE]
set -euo pipefail
cd "$(dirname "$0")/.."
rate=${1:-500}
seconds=${2:-60}
share=${3:-0.1}
cargo build --release -q -p graspkit-cli -p graspkit-service --example loadtest
bin=target/release/graspkit
work=$(mktemp -d)
trap 'kill "$writer" "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
$bin mesh make box --size 0.05,0.06,0.12 -o "$work/box.stl" >/dev/null
$bin plan --object "$work/box.stl" --gripper panda-hand --grasps 150 --restarts 4096 --quiet --db "$work/grasps.db"
$bin mesh make cylinder --radius 0.03 --height 0.1 -o "$work/can.stl" >/dev/null
$bin plan --object "$work/can.stl" --gripper panda-hand --grasps 40 --quiet -o "$work/can.json"
$bin db list --db "$work/grasps.db"
cat > "$work/request.json" <<'JSON'
{"object": "box", "top": 3,
 "object_pose": {"position": {"x": 0.55, "y": 0.0, "z": 0.06}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
 "scene": {"objects": [{"name": "table", "type": "box", "size": {"x": 1.0, "y": 1.0, "z": 0.02},
   "pose": {"position": {"x": 0.55, "y": 0, "z": -0.011}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}}]}}
JSON
$bin serve --db "$work/grasps.db" --config examples/select.yaml --listen 127.0.0.1:0 \
  2> "$work/server.log" &
server=$!
for _ in $(seq 100); do grep -q listening "$work/server.log" 2>/dev/null && break; sleep 0.1; done
addr=$(grep -o 'http://[0-9.:]*' "$work/server.log" | head -1 | sed 's|http://||')
probe() {
  local pid=$1
  echo "threads $(awk '/^Threads/ {print $2}' /proc/$pid/status)," \
    "fds $(ls /proc/$pid/fd | wc -l)," \
    "rss $(awk '/^VmRSS/ {print $2}' /proc/$pid/status) kB"
}
# Warm up (selector built, pool filled), then the baseline.
target/release/examples/loadtest "$addr" "$work/request.json" 200 2 0 >/dev/null
sleep 12
echo "server before: $(probe $server)"
( while true; do $bin db import "$work/can.json" --db "$work/grasps.db" --replace >/dev/null 2>&1; sleep 1; done ) &
writer=$!
status=0
# Two runs: what the server holds after the second must equal what it held after the
# first (tokio's idle blocking threads exit after 10 s, so each probe waits 12 s).
for run in 1 2; do
  target/release/examples/loadtest "$addr" "$work/request.json" "$rate" "$seconds" "$share" || status=1
  sleep 12
  echo "server after run $run: $(probe $server)"
done
kill "$writer"; wait "$writer" 2>/dev/null || true
echo "log lines: $(grep -c 'request' "$work/server.log"), 5xx logged: $(grep -c 'WARN' "$work/server.log" || true)"
curl -sf "http://$addr/health" >/dev/null && echo "server still answers /health"
kill -TERM "$server"; wait "$server" || true
exit $status
