# The goal of field_08.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.520
goal_y: 0.550
