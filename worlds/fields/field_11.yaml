# Random obstacle field 11 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.367, -0.563) in the world frame, i.e. goal_x 3.367, goal_y -0.563 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_11.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.522, y: -0.264, r: 0.202}
  - {x: 2.536, y: 0.824, r: 0.212}
  - {x: 3.400, y: 1.291, r: 0.153}
  - {x: 0.572, y: 0.838, r: 0.153}
  - {x: 0.827, y: -1.283, r: 0.140}
  - {x: 2.117, y: 1.107, r: 0.211}
