# The goal of field_18.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.394
goal_y: 0.325
