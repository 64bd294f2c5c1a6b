# The goal of field_16.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.030
goal_y: -0.054
