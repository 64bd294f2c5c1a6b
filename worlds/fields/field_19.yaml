# Random obstacle field 19 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.034, -0.343) in the world frame, i.e. goal_x 3.034, goal_y -0.343 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_19.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.655, y: 1.263, r: 0.249}
  - {x: 0.992, y: 0.758, r: 0.144}
  - {x: 1.442, y: -0.555, r: 0.134}
  - {x: 0.616, y: 0.397, r: 0.161}
  - {x: 0.861, y: -0.144, r: 0.221}
  - {x: 2.282, y: -0.068, r: 0.225}
