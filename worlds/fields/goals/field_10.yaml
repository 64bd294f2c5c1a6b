# The goal of field_10.yaml, relative to the robot start: params for obstacle_avoid.
goal_x: 3.671
goal_y: 0.428
