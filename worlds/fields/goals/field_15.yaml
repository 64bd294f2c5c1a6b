# The goal of field_15.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.084
goal_y: 0.114
