#!/usr/bin/env bash
# Installs what a fresh machine lacks to build graspkit: libclang (the qhull crate runs
# bindgen over the vendored Qhull headers). Rust and a C compiler are assumed present.
set -euo pipefail
if ! command -v cargo >/dev/null; then
  echo "error: cargo not found: install Rust (https://rustup.rs) first" >&2
  exit 1
fi
if ! ls /usr/lib/llvm-*/lib/libclang.so* >/dev/null 2>&1 && ! ldconfig -p 2>/dev/null | grep -q 'libclang\.so'; then
  echo "setup: installing libclang-dev (needed by the qhull crate's bindgen)" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev >/dev/null
fi
