# A 4 x 4 m room, the robot in the middle facing +x.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
  - [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0], [-2.0, -2.0]]
