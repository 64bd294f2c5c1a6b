# Random obstacle field 16 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.030, -0.054) in the world frame, i.e. goal_x 3.030, goal_y -0.054 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_16.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.010, y: 0.211, r: 0.152}
  - {x: 2.617, y: -0.943, r: 0.150}
  - {x: 1.939, y: 0.895, r: 0.188}
  - {x: 0.578, y: -1.108, r: 0.242}
  - {x: 1.482, y: 0.046, r: 0.165}
  - {x: 1.502, y: 1.261, r: 0.172}
