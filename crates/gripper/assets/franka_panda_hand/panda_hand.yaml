# Grasp metadata for the Franka hand (graspkit gripper sidecar; see docs/gripper-format.md).
name: panda-hand
planner: antipodal
root_link: panda_hand
# X_EG: the grasp frame G in the root link frame (the flange), metres / unit quaternion.
# Franka's TCP: 0.1034 m along +z, between the finger pads; +y is the closing axis.
grasp_frame:
  position: {x: 0.0, y: 0.0, z: 0.1034}
  orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
# Closing velocities (joint units per unit of closing): the fingers close as q decreases.
closing:
  panda_finger_joint1: -1.0
eigengrasps:
  mean: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}
  basis:
    - {panda_finger_joint1: 1.0, panda_finger_joint2: 1.0}
  bounds: [[-0.02, 0.02]]
# Virtual contacts: points on the inner face of each pad, outward normals, in the link
# frames (finger.obj's inner face is at y = -0.13 mm; the right finger's mesh is turned
# half a turn about z, so its face is at y = +0.13 mm).
contact_sets:
  pinch:
    - {link: panda_leftfinger, point: {x: -0.008, y: -0.00013, z: 0.035}, normal: {x: 0, y: -1, z: 0}}
    - {link: panda_leftfinger, point: {x: 0.008, y: -0.00013, z: 0.035}, normal: {x: 0, y: -1, z: 0}}
    - {link: panda_leftfinger, point: {x: -0.008, y: -0.00013, z: 0.048}, normal: {x: 0, y: -1, z: 0}}
    - {link: panda_leftfinger, point: {x: 0.008, y: -0.00013, z: 0.048}, normal: {x: 0, y: -1, z: 0}}
    - {link: panda_rightfinger, point: {x: -0.008, y: 0.00013, z: 0.035}, normal: {x: 0, y: 1, z: 0}}
    - {link: panda_rightfinger, point: {x: 0.008, y: 0.00013, z: 0.035}, normal: {x: 0, y: 1, z: 0}}
    - {link: panda_rightfinger, point: {x: -0.008, y: 0.00013, z: 0.048}, normal: {x: 0, y: 1, z: 0}}
    - {link: panda_rightfinger, point: {x: 0.008, y: 0.00013, z: 0.048}, normal: {x: 0, y: 1, z: 0}}
