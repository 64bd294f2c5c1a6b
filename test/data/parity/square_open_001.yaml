# A 1 m square (left turns) from a random start, open.
# Scene square_open_001 (square / open), written by the evaluator; its task: square_open_001.task.yaml
robot: {x: -0.127, y: -1.543, yaw: -1.462}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
