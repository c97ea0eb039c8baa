# Grasp metadata of the built-in Robotiq 2F-85-like jaw (graspkit gripper sidecar; see
# docs/gripper-format.md). Grasp frame G midway between the pad centres, 150 mm from the
# flange; +y is the closing axis. Joint value q: each pad's inner face from the grasp
# plane, 0-42.5 mm (a 0-85 mm opening).
name: robotiq-2f85
planner: antipodal
root_link: base
grasp_frame:
  position: {x: 0.0, y: 0.0, z: 0.15}
  orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
closing:
  left_finger_joint: -1.0
eigengrasps:
  mean: {left_finger_joint: 0.02125, right_finger_joint: 0.02125}
  basis:
    - {left_finger_joint: 1.0, right_finger_joint: 1.0}
  bounds: [[-0.02125, 0.02125]]
# The pipeline paper's ICR models (Fig. 8): more contact points model the pad better but
# cost more per energy evaluation. pinch: 3 x 5 points per pad (the default, first);
# pinch-line: 3 along the approach per pad, five times cheaper. Points on each pad's inner
# face (the link's y = 0 plane), outward normals, in the link frames.
contact_sets:
  pinch:
    - {link: left_finger, point: {x: -0.008, y: 0.0, z: 0.134}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: -0.008, y: 0.0, z: 0.142}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: -0.008, y: 0.0, z: 0.15}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: -0.008, y: 0.0, z: 0.158}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: -0.008, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.134}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.142}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.15}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.158}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.008, y: 0.0, z: 0.134}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.008, y: 0.0, z: 0.142}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.008, y: 0.0, z: 0.15}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.008, y: 0.0, z: 0.158}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.008, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: right_finger, point: {x: -0.008, y: 0.0, z: 0.134}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: -0.008, y: 0.0, z: 0.142}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: -0.008, y: 0.0, z: 0.15}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: -0.008, y: 0.0, z: 0.158}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: -0.008, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.134}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.142}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.15}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.158}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.008, y: 0.0, z: 0.134}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.008, y: 0.0, z: 0.142}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.008, y: 0.0, z: 0.15}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.008, y: 0.0, z: 0.158}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.008, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: 1.0, z: 0.0}}
  pinch-line:
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.134}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.15}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: left_finger, point: {x: 0.0, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: -1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.134}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.15}, normal: {x: 0.0, y: 1.0, z: 0.0}}
    - {link: right_finger, point: {x: 0.0, y: 0.0, z: 0.16599999999999998}, normal: {x: 0.0, y: 1.0, z: 0.0}}
