#!/usr/bin/env bash
# The Python package's tests: builds graspkit into a fresh virtual environment with
# maturin, runs the pytest suite (it compares against the `graspkit` CLI built by the Rust
# tests), runs the example, and checks the example with mypy --strict against the stubs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$root/$target ;; esac
venv=$target/python-venv
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check -r crates/python/requirements-test.txt
# The dev profile: its dependencies are built as the tests' are (opt-level 2), and an
# extension module cannot be built in the test profile (cargo makes it a test harness).
(cd crates/python && VIRTUAL_ENV=$venv "$venv/bin/maturin" develop --quiet)
# The CLI the suite compares against: the one the Rust tests built (`cargo build -p
# graspkit-cli` alone would resolve other features and rebuild half the dependencies).
export GRASPKIT_BIN=$target/debug/graspkit
if [ ! -x "$GRASPKIT_BIN" ]; then
  cargo build --quiet --workspace --bins
fi
(cd crates/python && MPLBACKEND=Agg "$venv/bin/python" -m pytest -q tests)
"$venv/bin/mypy" --strict examples/python
