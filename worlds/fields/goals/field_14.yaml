# The goal of field_14.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.516
goal_y: -0.313
