# Random obstacle field 2 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.050, -0.001) in the world frame, i.e. goal_x 3.050, goal_y -0.001 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_02.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.233, y: -0.072, r: 0.124}
  - {x: 1.138, y: 1.187, r: 0.150}
  - {x: 2.495, y: 0.829, r: 0.117}
  - {x: 1.861, y: -0.201, r: 0.163}
  - {x: 2.123, y: -1.039, r: 0.230}
  - {x: 3.243, y: 0.888, r: 0.245}
  - {x: 2.447, y: -0.513, r: 0.213}
