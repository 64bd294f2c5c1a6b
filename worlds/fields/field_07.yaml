# Random obstacle field 7 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.856, 0.361) in the world frame, i.e. goal_x 3.856, goal_y 0.361 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_07.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 0.971, y: -0.491, r: 0.208}
  - {x: 0.984, y: 0.054, r: 0.109}
  - {x: 1.057, y: -1.161, r: 0.187}
  - {x: 3.122, y: 0.317, r: 0.105}
  - {x: 3.506, y: -0.673, r: 0.206}
  - {x: 1.943, y: -0.546, r: 0.195}
  - {x: 0.375, y: 1.061, r: 0.168}
  - {x: 1.315, y: -0.719, r: 0.148}
  - {x: 2.778, y: 1.195, r: 0.219}
