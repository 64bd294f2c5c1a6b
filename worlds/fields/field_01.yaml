# Random obstacle field 1 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.407, -0.445) in the world frame, i.e. goal_x 3.407, goal_y -0.445 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_01.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.781, y: 1.074, r: 0.181}
  - {x: 2.998, y: -1.068, r: 0.152}
  - {x: 1.662, y: -0.912, r: 0.114}
  - {x: 1.020, y: -0.174, r: 0.224}
  - {x: 2.256, y: -1.146, r: 0.165}
  - {x: 3.135, y: 1.279, r: 0.203}
  - {x: 2.098, y: -0.735, r: 0.192}
