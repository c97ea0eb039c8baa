# Grasp metadata of the built-in Velvet Fingers-like gripper (graspkit gripper sidecar; see
# docs/gripper-format.md). Contact sets: pinch (distal inner faces) and envelope (proximal
# inner faces and palm); one belt per phalanx; planner: normal (the Velvet Fingers paper
# plans along surface normals, its Algorithm 1).
name: velvet
root_link: palm
grasp_frame:
  position:
    x: 0.0
    "y": 0.0
    z: 0.1
  orientation:
    x: 0.0
    "y": 0.0
    z: 0.0
    w: 1.0
closing:
  left_proximal_joint: 1.0
keeps_closing:
- left_distal_joint
- right_distal_joint
eigengrasps:
  mean:
    left_distal_joint: 0.0
    left_proximal_joint: 0.65
    right_distal_joint: 0.0
    right_proximal_joint: 0.0
  basis:
  - left_proximal_joint: 1.0
  bounds:
  - - -0.95
    - 0.95
contact_sets:
  pinch:
  - link: left_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.0125
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.04000000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.0125
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.04000000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.0125
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: -0.01
      "y": -0.01
      z: 0.04000000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.0125
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_distal
    point:
      x: 0.01
      "y": -0.01
      z: 0.04000000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  envelope:
  - link: left_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.015
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.048
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.015
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: left_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.048
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.015
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: -0.01
      "y": -0.01
      z: 0.048
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.015
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: right_proximal
    point:
      x: 0.01
      "y": -0.01
      z: 0.048
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: palm
    point:
      x: -0.02
      "y": -0.015
      z: 0.04
    normal:
      x: 0.0
      "y": 0.0
      z: 1.0
  - link: palm
    point:
      x: -0.02
      "y": 0.015
      z: 0.04
    normal:
      x: 0.0
      "y": 0.0
      z: 1.0
  - link: palm
    point:
      x: 0.02
      "y": -0.015
      z: 0.04
    normal:
      x: 0.0
      "y": 0.0
      z: 1.0
  - link: palm
    point:
      x: 0.02
      "y": 0.015
      z: 0.04
    normal:
      x: 0.0
      "y": 0.0
      z: 1.0
active_surfaces:
  left_proximal_belt:
    link: left_proximal
    center:
      x: 0.0
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
    drive:
      x: 0.0
      "y": 0.0
      z: -1.0
    length: 0.06
    width: 0.03
  left_distal_belt:
    link: left_distal
    center:
      x: 0.0
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
    drive:
      x: 0.0
      "y": 0.0
      z: -1.0
    length: 0.05
    width: 0.03
  right_proximal_belt:
    link: right_proximal
    center:
      x: 0.0
      "y": -0.01
      z: 0.03
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
    drive:
      x: 0.0
      "y": 0.0
      z: -1.0
    length: 0.06
    width: 0.03
  right_distal_belt:
    link: right_distal
    center:
      x: 0.0
      "y": -0.01
      z: 0.025
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
    drive:
      x: 0.0
      "y": 0.0
      z: -1.0
    length: 0.05
    width: 0.03
springs:
  left_distal_joint:
    stiffness: 0.05
    rest: 0.0
  right_distal_joint:
    stiffness: 0.05
    rest: 0.0
planner: normal
