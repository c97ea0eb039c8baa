#!/usr/bin/env bash
# Lift-test agreement with MuJoCo (issue 14): plans 40 grasps per object plus 18 perturbed
# ones, runs each through `graspkit simulate lift` and through the same protocol in MuJoCo
# (scripts/agreement.py), and prints a confusion table. Installs MuJoCo from PyPI into
# target/agreement-venv. A measurement tool, not part of CI.
# Usage: scripts/agreement.sh [NAME=MESH@SCALE ...]   (default: shapes `mesh make` writes,
# and the example objects of ../shared/data when that folder exists)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p graspkit-cli
gk=$PWD/target/release/graspkit
venv=target/agreement-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q mujoco numpy
fi
work=$(mktemp -d)
objects=("$@")
if [ ${#objects[@]} -eq 0 ]; then
  "$gk" mesh make box --size 0.05,0.06,0.12 -o "$work/box.stl" 2>/dev/null
  "$gk" mesh make cylinder --radius 0.033 --height 0.12 -o "$work/cylinder.stl" 2>/dev/null
  "$gk" mesh make sphere --radius 0.035 -o "$work/sphere.stl" 2>/dev/null
  "$gk" mesh make bottle -o "$work/bottle.stl" 2>/dev/null
  "$gk" mesh make cup -o "$work/cup.stl" 2>/dev/null
  "$gk" mesh make box --size 0.15,0.1,0.012 -o "$work/flat.stl" 2>/dev/null
  "$gk" mesh make sphere --radius 0.012 -o "$work/small.stl" 2>/dev/null
  "$gk" mesh make banana -o "$work/banana.stl" 2>/dev/null
  objects=(box="$work/box.stl@1" cylinder="$work/cylinder.stl@1" sphere="$work/sphere.stl@1"
    bottle="$work/bottle.stl@1" cup="$work/cup.stl@1" flat="$work/flat.stl@1" small="$work/small.stl@1"
    banana="$work/banana.stl@1")
  shared=../shared/data/objects
  if [ -d "$shared" ]; then
    for o in bottle bread can cereal lemon; do objects+=("rs-$o=$shared/robosuite/$o.stl@1"); done
    objects+=("rs-milk=$shared/robosuite/milk.stl@0.9" "pb-mug=$shared/pybullet/mug.obj@1"
      "pb-duck=$shared/pybullet/duck_vhacd.obj@0.05")
  fi
fi
"$venv/bin/python" scripts/agreement.py "$gk" "$work" "${objects[@]}"
