# Grasp metadata of the built-in BarrettHand-like hand (graspkit gripper sidecar; see
# docs/gripper-format.md). Two eigengrasps: flex all fingers, spread.
name: barrett
root_link: palm
grasp_frame:
  position:
    x: 0.0
    "y": 0.0
    z: 0.13
  orientation:
    x: 0.0
    "y": 0.0
    z: 0.0
    w: 1.0
closing:
  f1_flex: 1.0
  f2_flex: 1.0
  f3_flex: 1.0
keeps_closing:
- f1_distal
- f2_distal
- f3_distal
eigengrasps:
  mean:
    f1_distal: 0.0
    f1_flex: 1.2217304763960306
    f1_spread: 0.0
    f2_distal: 0.0
    f2_flex: 1.2217304763960306
    f2_spread: 0.0
    f3_distal: 0.0
    f3_flex: 1.2217304763960306
    f3_spread: 0.0
  basis:
  - f1_flex: 1.0
    f2_flex: 1.0
    f3_flex: 1.0
  - f1_spread: 1.0
  bounds:
  - - -1.2217304763960306
    - 1.2217304763960306
  - - 0.0
    - 3.141592653589793
# The first set is the default energy's: pinch (fingertips), then envelope (whole fingers).
contact_sets:
  pinch:
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  envelope:
  - link: f1_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.0175
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.035
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.052500000000000005
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.06440000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f1_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.0175
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.035
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.052500000000000005
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.06440000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f2_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.0175
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.035
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.052500000000000005
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_proximal
    point:
      x: 0.0
      "y": -0.012
      z: 0.06440000000000001
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.014
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.028
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.042
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
  - link: f3_distal
    point:
      x: 0.0
      "y": -0.011
      z: 0.05152
    normal:
      x: 0.0
      "y": -1.0
      z: 0.0
active_surfaces: {}
