# Random obstacle field 15 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.084, 0.114) in the world frame, i.e. goal_x 3.084, goal_y 0.114 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_15.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.497, y: 1.030, r: 0.128}
  - {x: 1.437, y: -0.225, r: 0.149}
  - {x: 1.121, y: 0.508, r: 0.231}
  - {x: 2.216, y: -1.010, r: 0.182}
  - {x: 0.461, y: -1.222, r: 0.125}
