# Random obstacle field 20 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.113, -0.045) in the world frame, i.e. goal_x 3.113, goal_y -0.045 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_20.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.113, y: -0.531, r: 0.127}
  - {x: 1.139, y: -0.221, r: 0.179}
  - {x: 3.116, y: 1.296, r: 0.107}
  - {x: 0.696, y: 0.274, r: 0.174}
  - {x: 1.610, y: 0.403, r: 0.114}
  - {x: 1.512, y: -0.249, r: 0.114}
  - {x: 1.809, y: -0.285, r: 0.134}
  - {x: 1.195, y: 0.763, r: 0.119}
