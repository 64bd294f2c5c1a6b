# Random obstacle field 17 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.481, 0.162) in the world frame, i.e. goal_x 3.481, goal_y 0.162 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_17.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 3.088, y: -0.382, r: 0.115}
  - {x: 1.247, y: 0.755, r: 0.222}
  - {x: 2.613, y: 0.902, r: 0.228}
  - {x: 2.122, y: -0.177, r: 0.172}
  - {x: 1.487, y: 0.146, r: 0.184}
  - {x: 3.298, y: -0.894, r: 0.130}
