# Refused: robot.yaw is not a number.
robot: {x: 0.0, y: 0.0, yaw: north}
