# Grasp metadata of the built-in FROG-like soft hand (graspkit gripper sidecar; see
# docs/gripper-format.md). The first finger's base flexure is the cable; every other
# flexure follows it (mimic) and keeps closing once blocked.
name: frog
root_link: palm
grasp_frame:
  position:
    x: 0.0
    "y": 0.0
    z: 0.05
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
    f0_j0: 0.0
    f0_j1: 0.0
    f0_j2: 0.0
    f1_j0: 0.0
    f1_j1: 0.0
    f1_j2: 0.0
    f2_j0: 0.0
    f2_j1: 0.0
    f2_j2: 0.0
    f3_j0: 0.0
    f3_j1: 0.0
    f3_j2: 0.0
    f4_j0: 0.0
    f4_j1: 0.0
    f4_j2: 0.0
  basis:
  - f0_j1: 1.0
  bounds:
  - - 0.0
    - 1.3962634015954636
contact_sets:
  envelope:
  - link: f0_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f0_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f0_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f0_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f0_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.0075
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f0_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.017499999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.0075
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.017499999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.0075
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.017499999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.0075
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.017499999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l0
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.009
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l1
    point:
      x: 0.0
      "y": -0.008
      z: 0.020999999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.0075
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f4_l2
    point:
      x: 0.0
      "y": -0.008
      z: 0.017499999999999998
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
active_surfaces: {}
springs:
  f0_j1:
    stiffness: 0.02
    rest: 0.0
  f0_j2:
    stiffness: 0.02
    rest: 0.0
  f1_j1:
    stiffness: 0.02
    rest: 0.0
  f1_j2:
    stiffness: 0.02
    rest: 0.0
  f2_j1:
    stiffness: 0.02
    rest: 0.0
  f2_j2:
    stiffness: 0.02
    rest: 0.0
  f3_j1:
    stiffness: 0.02
    rest: 0.0
  f3_j2:
    stiffness: 0.02
    rest: 0.0
  f4_j1:
    stiffness: 0.02
    rest: 0.0
  f4_j2:
    stiffness: 0.02
    rest: 0.0
