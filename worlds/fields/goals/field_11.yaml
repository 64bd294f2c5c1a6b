# The goal of field_11.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.367
goal_y: -0.563
