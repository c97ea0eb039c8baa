# Selection for the Franka Panda with its hand, up to a collision-free arm motion: the
# first grasp (by rank) that has IK, a free hand, and a transit, approach and lift for the
# whole arm (the Velvet paper's online phase; see docs/selection.md and docs/motion.md).
robot: {builtin: panda}
heuristics:
  - {type: joint_space_filter, margin: 0.05}
  - {type: collision_filter, pregrasp_offset: 0.10}
  - {type: motion_plan_filter, pregrasp_offset: 0.10, lift: {x: 0, y: 0, z: 0.10}, time_limit: 0.5, seed: 0}
  - {type: euclidean_distance, weight: 1.0}
  - {type: roll_distance, weight: 0.2}
  - {type: pitch_distance, weight: 0.2}
  - {type: yaw_distance, weight: 0.2}
  - {type: orientation_change, weight: 1.0}
  - {type: quality, weight: 1.0}
mode: first_feasible
