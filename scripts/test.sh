#!/usr/bin/env bash
# Runs the whole test suite (unit, property, integration and doc tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run --workspace --no-fail-fast
else
  cargo test --workspace --all-targets --no-fail-fast
fi
cargo test --workspace --doc --quiet
bash scripts/python-test.sh
bash scripts/browser-test.sh
