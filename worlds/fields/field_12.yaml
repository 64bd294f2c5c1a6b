# Random obstacle field 12 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.338, -0.426) in the world frame, i.e. goal_x 3.338, goal_y -0.426 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_12.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.321, y: -0.405, r: 0.198}
  - {x: 1.741, y: 0.235, r: 0.197}
  - {x: 1.770, y: -1.283, r: 0.168}
  - {x: 0.650, y: 0.288, r: 0.134}
  - {x: 0.995, y: -0.288, r: 0.222}
  - {x: 1.254, y: -1.019, r: 0.127}
