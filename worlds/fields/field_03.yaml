# Random obstacle field 3 of 20, written by tools/gen_obstacle_fields.py --seed 1 --count 20; do not edit.
# GOAL: (3.497, -0.168) in the world frame, i.e. goal_x 3.497, goal_y -0.168 relative to the start
# (the robot starts at the origin facing +x); the same goal is in goals/field_03.yaml.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.862, y: -0.121, r: 0.104}
  - {x: 1.471, y: -0.064, r: 0.168}
  - {x: 0.607, y: -0.533, r: 0.151}
  - {x: 1.141, y: 1.028, r: 0.158}
  - {x: 2.938, y: -0.954, r: 0.120}
  - {x: 2.895, y: 0.965, r: 0.127}
  - {x: 2.528, y: -0.912, r: 0.177}
  - {x: 1.822, y: -1.046, r: 0.109}
