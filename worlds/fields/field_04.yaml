# Random obstacle field 4 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.421, 0.571) in the world frame, i.e. goal_x 3.421, goal_y 0.571 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_04.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 2.146, y: 0.440, r: 0.196}
  - {x: 1.468, y: -1.142, r: 0.215}
  - {x: 3.213, y: -0.908, r: 0.193}
  - {x: 0.535, y: -0.687, r: 0.101}
  - {x: 2.744, y: -0.968, r: 0.114}
  - {x: 2.054, y: -0.179, r: 0.105}
  - {x: 3.282, y: -0.533, r: 0.104}
  - {x: 1.276, y: -0.145, r: 0.207}
  - {x: 3.044, y: -0.275, r: 0.125}
