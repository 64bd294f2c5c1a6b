# Random obstacle field 6 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.347, -0.326) in the world frame, i.e. goal_x 3.347, goal_y -0.326 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_06.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 0.987, y: 0.202, r: 0.199}
  - {x: 2.864, y: 1.037, r: 0.234}
  - {x: 3.572, y: 0.350, r: 0.188}
  - {x: 1.658, y: -1.223, r: 0.100}
  - {x: 2.849, y: -1.276, r: 0.139}
