# The goal of field_17.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.481
goal_y: 0.162
