#!/usr/bin/env bash
# The main job on built-in example data: make a bottle, report it, score grasps on it,
# close a gripper on a box, plan grasps on the bottle, on a ball and (from the launch file
# examples/plan.yaml) on an L-bracket, and store a box's
# grasps in a database and select one for a Panda arm on a table (and, with its arm
# motion, in clutter); design a modular
# gripper for the ball; lift-test grasps of the bottle in physics and pull a can into the
# Velvet hand with its belts; turn the ball in the BOP belt gripper; close FROG's cable
# on the ball in soft and hard mode.
# Writes into ./demo-output (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo build --release --quiet -p graspkit-cli
gk=target/release/graspkit
out=${1:-demo-output}
mkdir -p "$out"
set -x
$gk mesh make bottle --segments 128 --rings 60 -o "$out/bottle.stl"
$gk mesh info "$out/bottle.stl"
$gk quality examples/bottle_three_finger_grasp.json
$gk quality examples/parallel_jaw_grasp.json --json
$gk quality examples/tetrahedron_grasp.json --json
$gk mesh make box --size 0.06,0.05,0.12 -o "$out/box.stl"
$gk grasp eval --object "$out/box.stl" --gripper robotiq-2f85 --pose examples/box_top_grasp_pose.json --close --export "$out/box_grasp.glb"
$gk plan --object "$out/bottle.stl" --gripper robotiq-2f85 --out "$out/bottle_grasps.yaml"
$gk mesh make sphere --radius 0.035 -o "$out/ball.stl"
$gk plan --object "$out/ball.stl" --gripper barrett --grasps 50 --out "$out/ball_grasps.json"
$gk plan --config examples/plan.yaml --out "$out/bracket_grasps.yaml" --quiet
rm -f "$out"/grasps.db*
$gk plan --object "$out/box.stl" --gripper panda-hand --grasps 150 --db "$out/grasps.db"
$gk db list --db "$out/grasps.db"
$gk select --db "$out/grasps.db" --object box --object-pose examples/box_seen_pose.json \
    --config examples/select.yaml --scene examples/table_scene.yaml --top 3
# The same box among five neighbours, up to a collision-free motion of the whole arm.
$gk select --db "$out/grasps.db" --object box --object-pose examples/box_seen_pose.json \
    --config examples/select_motion.yaml --scene examples/clutter_scene.yaml --target box
$gk design --object "$out/ball.stl" --quiet --out "$out/designed_gripper"
$gk plan --object "$out/bottle.stl" --gripper robotiq-2f85 --grasps 20 --out "$out/bottle_grasps20.yaml" --quiet
$gk simulate lift --object "$out/bottle.stl" --gripper robotiq-2f85 --grasps "$out/bottle_grasps20.yaml" \
    --mass 0.3 --record "$out/bottle_lift0.glb"
$gk mesh make cylinder --radius 0.02 --height 0.08 -o "$out/can.stl"
$gk simulate pull-in --object "$out/can.stl" --gripper velvet --pose examples/velvet_pinch_pose.json --mass 0.1
# In hand: the BOP's belts turn the 35 mm ball half a turn about x of the grasp frame.
$gk inhand primitive --object "$out/ball.stl" --mass 0.05 --mu 0.5 --primitive pitch --amount 3.14159 --record "$out/ball_pitch.glb"
# ...and a cube's grasp modes: which faces the fingers hold; no belt motion leaves a mode.
$gk mesh make box --size 0.05,0.05,0.05 -o "$out/cube.stl"
$gk inhand modes --object "$out/cube.stl" --grasps 100 --connect 1
# FROG: soft mode's calibration by contact-free closes, a soft and a hard grasp of the
# ball by the cable; the thesis's torsion test on a flexure and the model fitted to it.
$gk frog calibrate --trials 3 -o "$out/frog.calibration.json"
$gk frog grasp --object "$out/ball.stl" --mode soft --epsilon 0.2 --calibration "$out/frog.calibration.json"
$gk frog grasp --object "$out/ball.stl" --mode hard --trace "$out/frog_hard.csv" --record "$out/frog_hard.glb"
$gk frog pull --object "$out/ball.stl" --mode hard --speed 0.01 --csv "$out/frog_pull.csv" --plot "$out/frog_pull.svg"
$gk frog flexure-data -o "$out/flexure_chirp.csv"
$gk frog flexure-fit --data "$out/flexure_chirp.csv" --compare-reference
echo "demo: look at the stored grasps and review them: $gk view --db $out/grasps.db (then open http://127.0.0.1:8090/)"
