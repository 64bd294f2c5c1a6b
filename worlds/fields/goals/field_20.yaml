# The goal of field_20.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.113
goal_y: -0.045
