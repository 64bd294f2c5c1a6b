# Random obstacle field 18 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.394, 0.325) in the world frame, i.e. goal_x 3.394, goal_y 0.325 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_18.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.597, y: 0.745, r: 0.148}
  - {x: 2.801, y: -0.814, r: 0.179}
  - {x: 0.684, y: 0.550, r: 0.219}
  - {x: 1.608, y: 0.215, r: 0.235}
  - {x: 3.634, y: -1.021, r: 0.108}
