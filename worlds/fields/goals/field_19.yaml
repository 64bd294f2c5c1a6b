# The goal of field_19.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.034
goal_y: -0.343
