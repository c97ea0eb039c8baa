# Selection for the Franka Panda with its hand (see docs/selection.md).
robot: {builtin: panda}
heuristics:
  - {type: joint_space_filter, margin: 0.05}
  - {type: collision_filter, pregrasp_offset: 0.10}
  - {type: euclidean_distance, weight: 1.0}
  - {type: depth_distance, weight: 0.5}
  - {type: roll_distance, weight: 0.2}
  - {type: pitch_distance, weight: 0.2}
  - {type: yaw_distance, weight: 0.2}
  - {type: orientation_change, weight: 1.0}
  - {type: quality, weight: 1.0}
mode: best
