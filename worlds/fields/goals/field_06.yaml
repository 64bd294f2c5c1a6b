# The goal of field_06.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.347
goal_y: -0.326
