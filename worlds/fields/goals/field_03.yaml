# The goal of field_03.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.497
goal_y: -0.168
