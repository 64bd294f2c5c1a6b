# Refused: person.speed has no value.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
person:
  path: [[1.0, 0.0], [2.0, 0.0]]
  speed:
