# The goal of field_02.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.050
goal_y: -0.001
