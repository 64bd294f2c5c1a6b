# The goal of field_07.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.856
goal_y: 0.361
