# A table top at z = 0 in front of the arm and a can beside the object (base frame, metres).
objects:
  - {name: table, type: box, size: {x: 1.2, y: 1.2, z: 0.04},
     pose: {position: {x: 0.55, y: 0, z: -0.02}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
  - {name: can, type: cylinder, radius: 0.033, height: 0.12,
     pose: {position: {x: 0.55, y: 0.12, z: 0.06}, orientation: {x: 0, y: 0, z: 0, w: 1}}}
