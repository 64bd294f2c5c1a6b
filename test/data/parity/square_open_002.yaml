# A 1 m square (left turns) from a random start, open.
# Scene square_open_002 (square / open), written by the evaluator; its task: square_open_002.task.yaml
robot: {x: -0.949, y: -2.092, yaw: 2.085}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
