#!/usr/bin/env bash
# Designs a gripper for each of the modular-grasping paper's Table II objects (M = 3; the
# aircraft M = 5 with twists 0° and 90°) and draws each holding its object into
# docs/images/design/table2.png. Needs python3 with venv; not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p graspkit-cli
gk=target/release/graspkit
venv=target/pictures-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q matplotlib pyyaml
fi
work=$(mktemp -d)
runs=()
for o in ketchup phone book flask cup glass aircraft; do
  extra=(--max-modules-per-finger 3)
  [ "$o" = aircraft ] && extra=(--max-modules-per-finger 5 --twists 0,90)
  "$gk" design --object "$o" "${extra[@]}" --quiet --out "$work/$o" >/dev/null
  runs+=("$o=$work/$o")
done
mkdir -p docs/images/design
"$venv/bin/python" scripts/render_scene.py "$gk" docs/images/design/table2.png "${runs[@]}"
echo "wrote docs/images/design/table2.png"
