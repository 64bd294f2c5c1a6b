# Random obstacle field 13 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.692, 0.113) in the world frame, i.e. goal_x 3.692, goal_y 0.113 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_13.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.533, y: 1.114, r: 0.144}
  - {x: 1.091, y: 0.662, r: 0.156}
  - {x: 2.811, y: -0.520, r: 0.117}
  - {x: 2.308, y: 0.899, r: 0.141}
  - {x: 1.110, y: -0.171, r: 0.125}
  - {x: 2.433, y: -0.213, r: 0.195}
  - {x: 2.521, y: -1.219, r: 0.194}
  - {x: 0.707, y: -0.581, r: 0.248}
  - {x: 3.420, y: 0.783, r: 0.115}
