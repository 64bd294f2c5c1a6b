# Random obstacle field 5 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.483, 0.483) in the world frame, i.e. goal_x 3.483, goal_y 0.483 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_05.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.730, y: 1.152, r: 0.196}
  - {x: 1.346, y: 0.129, r: 0.127}
  - {x: 0.727, y: 1.022, r: 0.155}
  - {x: 1.022, y: -1.204, r: 0.201}
  - {x: 3.066, y: -0.528, r: 0.108}
  - {x: 2.009, y: -0.611, r: 0.113}
  - {x: 2.560, y: 0.985, r: 0.131}
  - {x: 1.949, y: -0.145, r: 0.176}
  - {x: 3.604, y: -0.333, r: 0.160}
