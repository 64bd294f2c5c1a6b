# A field of round obstacles between the start and the goal.
# GOAL: (3.5, 0.0) in the world frame, i.e. goal_x 3.5, goal_y 0.0 relative to the start
# (the robot starts at the origin facing +x). The field is open on the sides (no walls) so a
# planner can go round; one obstacle sits dead ahead on the straight line to the goal.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.0, y: 0.0, r: 0.15}
  - {x: 1.5, y: 0.7, r: 0.15}
  - {x: 1.6, y: -0.6, r: 0.2}
  - {x: 2.3, y: 0.2, r: 0.15}
  - {x: 2.6, y: -0.9, r: 0.15}
  - {x: 2.8, y: 0.9, r: 0.12}
  - {x: 0.8, y: -1.1, r: 0.15}
  - {x: 0.9, y: 1.2, r: 0.15}
