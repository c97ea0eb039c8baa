#!/usr/bin/env bash
# The viewer's tests in a real browser: Debian's Chromium (installed here when missing and
# the machine allows it) driven by playwright-core from npm, against `graspkit view` on
# loopback. Also checks that the committed page script is what its sources build.
# Skips, saying why, only when Chromium cannot be installed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$root/$target ;; esac
if ! command -v chromium >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo -n"
  echo "browser-test: installing Debian's chromium" >&2
  { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null; } || true
fi
if ! command -v chromium >/dev/null 2>&1; then
  echo "browser-test: SKIPPED: Chromium is not installed and could not be installed (apt-get install chromium)" >&2
  exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "error: npm not found: the browser tests need Node.js and npm" >&2
  exit 1
fi
cd web
npm ci --no-audit --no-fund --loglevel=error
built=$(mktemp --suffix=.js)
node build.mjs --out "$built" >/dev/null 2>&1
if ! cmp -s "$built" ../crates/viewer/assets/viewer.js; then
  echo "error: crates/viewer/assets/viewer.js is not what web/src builds: run 'npm run build' in web/ and commit it" >&2
  rm -f "$built"
  exit 1
fi
rm -f "$built"
export GRASPKIT_BIN=${GRASPKIT_BIN:-$target/debug/graspkit}
if [ ! -x "$GRASPKIT_BIN" ]; then
  (cd "$root" && cargo build --quiet --workspace --bins)
fi
export GRASPKIT_SHOTS=${GRASPKIT_SHOTS:-$target/viewer-shots}
node --test --test-reporter=spec tests/
echo "browser-test: screenshots and figures in $GRASPKIT_SHOTS" >&2
