# The goal of field_05.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.483
goal_y: 0.483
