# Random obstacle field 9 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.354, 0.154) in the world frame, i.e. goal_x 3.354, goal_y 0.154 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_09.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.619, y: -0.112, r: 0.217}
  - {x: 1.738, y: 0.747, r: 0.168}
  - {x: 1.306, y: -0.604, r: 0.162}
  - {x: 0.734, y: 0.119, r: 0.203}
  - {x: 2.629, y: -1.273, r: 0.214}
  - {x: 3.106, y: 1.031, r: 0.164}
