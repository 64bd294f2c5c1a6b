# The goal of field_04.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.421
goal_y: 0.571
