# Random obstacle field 14 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.516, -0.313) in the world frame, i.e. goal_x 3.516, goal_y -0.313 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_14.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.785, y: 0.458, r: 0.193}
  - {x: 0.910, y: 1.154, r: 0.173}
  - {x: 0.319, y: -0.740, r: 0.185}
  - {x: 0.820, y: 0.048, r: 0.121}
  - {x: 2.265, y: 0.066, r: 0.182}
