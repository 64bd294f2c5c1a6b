# Refused: the robot starts on top of an obstacle.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 0.1, y: 0.0, r: 0.15}
