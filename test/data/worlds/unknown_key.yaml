# Refused: "wall" is not a key (it is "walls").
robot: {x: 0.0, y: 0.0, yaw: 0.0}
wall:
  - [[-2.0, -2.0], [2.0, -2.0]]
