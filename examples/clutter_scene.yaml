# The box of examples/box_seen_pose.json among neighbours on a table (base frame, metres).
# `box` is the object itself: pass `--target box` so the hand may touch it and the lift
# carries it.
objects:
  - {name: table, type: box, size: {x: 1.2, y: 1.2, z: 0.04},
     pose: {position: {x: 0.55, y: 0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  - {name: box, type: box, size: {x: 0.06, y: 0.05, z: 0.12},
     pose: {position: {x: 0.55, y: 0.0, z: 0.06}, orientation: {x: 0, y: 0, z: 0.2588190451, w: 0.9659258263}}}
  - {name: can, type: cylinder, radius: 0.033, height: 0.12,
     pose: {position: {x: 0.55, y: 0.13, z: 0.06}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  - {name: bottle, type: cylinder, radius: 0.035, height: 0.25,
     pose: {position: {x: 0.44, y: -0.1, z: 0.125}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  - {name: carton, type: box, size: {x: 0.08, y: 0.16, z: 0.2},
     pose: {position: {x: 0.68, y: -0.05, z: 0.1}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  - {name: mug, type: cylinder, radius: 0.04, height: 0.1,
     pose: {position: {x: 0.42, y: 0.15, z: 0.05}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
