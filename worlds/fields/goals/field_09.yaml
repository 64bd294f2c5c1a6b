# The goal of field_09.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.354
goal_y: 0.154
