#!/usr/bin/env bash
# The holding-force table of docs/frog.md (thesis §4.2.1, Fig. 4-6): spheres, cylinders
# and triangular prisms of 40, 70 and 100 mm, each grasped by the simulated FROG in hard
# and soft mode and pulled out at 1 mm/s until it leaves or 250 N.
# Usage: scripts/frog_holding.sh [OUT_DIR] (default target/frog-holding); needs a built
# graspkit (GRASPKIT_BIN, default target/release/graspkit).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/frog-holding}
bin=${GRASPKIT_BIN:-target/release/graspkit}
mkdir -p "$out"
"$bin" frog calibrate -o "$out/frog.calibration.json" > /dev/null
for d in 40 70 100; do
  r=$(awk "BEGIN { print $d / 2000 }")
  # A prism of side d: a three-sided cylinder of circumradius d / sqrt(3).
  t=$(awk "BEGIN { print $d / 1000 / sqrt(3) }")
  "$bin" mesh make sphere --radius "$r" -o "$out/sphere$d.stl" > /dev/null
  "$bin" mesh make cylinder --radius "$r" --height 0.1 -o "$out/cylinder$d.stl" > /dev/null
  "$bin" mesh make cylinder --segments 3 --radius "$t" --height 0.1 -o "$out/prism$d.stl" > /dev/null
done
for shape in sphere cylinder prism; do
  for d in 40 70 100; do
    name=$shape$d
    "$bin" frog pull --object "$out/$name.stl" --mu 1.0 --calibration "$out/frog.calibration.json" \
      --csv "$out/$name.csv" --plot "$out/$name.svg" --json > "$out/$name.json"
    echo "$name done" >&2
  done
done
