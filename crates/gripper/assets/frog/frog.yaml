# Grasp metadata of graspkit's FROG (graspkit gripper sidecar; docs/gripper-format.md).
# Written by scripts/frog_asset.py; the URDF's header says what is assumed. For the
# kinematic planner the first proximal flexure is the closing joint and every other
# flexure follows it and keeps closing once blocked; the simulator instead pulls the
# cable (tendon) against the flexure springs.
name: frog
root_link: palm
grasp_frame:
  position:
    x: 0
    "y": 0
    z: 0.058
  orientation:
    x: 0.0
    "y": 0.0
    z: 0.0
    w: 1.0
closing:
  f0_j1: 1.0
keeps_closing:
- f1_j1
- f2_j1
- f3_j1
- f4_j1
- f0_j2
- f1_j2
- f2_j2
- f3_j2
- f4_j2
eigengrasps:
  mean:
    f0_j1: 0.0
    f0_j2: 0.0
    f1_j1: 0.0
    f1_j2: 0.0
    f2_j1: 0.0
    f2_j2: 0.0
    f3_j1: 0.0
    f3_j2: 0.0
    f4_j1: 0.0
    f4_j2: 0.0
  basis:
  - f0_j1: 1.0
  bounds:
  - - 0.0
    - 0.872665
contact_sets:
  envelope:
  - link: f0_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0114
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f0_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0285
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f0_l2
    point:
      x: 0
      "y": -0.007
      z: 0.012
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f0_l2
    point:
      x: 0
      "y": -0.007
      z: 0.03
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f1_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0114
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f1_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0285
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f1_l2
    point:
      x: 0
      "y": -0.007
      z: 0.012
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f1_l2
    point:
      x: 0
      "y": -0.007
      z: 0.03
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f2_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0114
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f2_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0285
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f2_l2
    point:
      x: 0
      "y": -0.007
      z: 0.012
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f2_l2
    point:
      x: 0
      "y": -0.007
      z: 0.03
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f3_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0114
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f3_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0285
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f3_l2
    point:
      x: 0
      "y": -0.007
      z: 0.012
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f3_l2
    point:
      x: 0
      "y": -0.007
      z: 0.03
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f4_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0114
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f4_l1
    point:
      x: 0
      "y": -0.007
      z: 0.0285
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f4_l2
    point:
      x: 0
      "y": -0.007
      z: 0.012
    normal:
      x: 0
      "y": -1
      z: 0
  - link: f4_l2
    point:
      x: 0
      "y": -0.007
      z: 0.03
    normal:
      x: 0
      "y": -1
      z: 0
springs:
  f0_j1:
    stiffness: 0.048
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f1_j1:
    stiffness: 0.048
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f2_j1:
    stiffness: 0.048
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f3_j1:
    stiffness: 0.048
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f4_j1:
    stiffness: 0.048
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f0_j2:
    stiffness: 0.096
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f1_j2:
    stiffness: 0.096
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f2_j2:
    stiffness: 0.096
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f3_j2:
    stiffness: 0.096
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
  f4_j2:
    stiffness: 0.096
    rest: 0.0
    backstop:
      angle: 0.0
      stiffness: 2.4
tendon:
  spool_radius: 0.0115
  max_tension: 10.0
  friction:
    mu: 0.1
    wrap: 1.5708
  route:
  - link: f0_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f1_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f2_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f3_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f4_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f0_l2
    point:
      x: 0
      "y": 0.011
      z: 0.032
  - link: f0_l0
    point:
      x: 0
      "y": 0
      z: 0.02
