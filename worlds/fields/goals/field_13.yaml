# The goal of field_13.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.692
goal_y: 0.113
