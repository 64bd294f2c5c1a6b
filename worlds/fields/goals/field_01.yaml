# The goal of field_01.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.407
goal_y: -0.445
