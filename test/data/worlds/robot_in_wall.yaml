# Refused: the robot starts 0.1 m from a wall, closer than its radius.
robot: {x: 1.9, y: 0.0, yaw: 0.0}
walls:
  - [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0], [-2.0, -2.0]]
