# Random obstacle field 8 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.520, 0.550) in the world frame, i.e. goal_x 3.520, goal_y 0.550 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_08.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 0.585, y: 0.693, r: 0.115}
  - {x: 2.673, y: 1.263, r: 0.189}
  - {x: 2.656, y: 0.102, r: 0.230}
  - {x: 1.208, y: -0.039, r: 0.180}
  - {x: 1.067, y: 0.610, r: 0.248}
  - {x: 1.621, y: -1.021, r: 0.114}
  - {x: 3.059, y: -0.332, r: 0.233}
