# Random obstacle field 10 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.671, 0.428) in the world frame, i.e. goal_x 3.671, goal_y 0.428 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_10.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.262, y: -0.232, r: 0.162}
  - {x: 0.823, y: 0.973, r: 0.232}
  - {x: 1.607, y: -0.601, r: 0.204}
  - {x: 1.739, y: 0.264, r: 0.209}
  - {x: 2.204, y: -1.263, r: 0.178}
  - {x: 0.393, y: 1.264, r: 0.116}
