# The goal of field_12.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.338
goal_y: -0.426
