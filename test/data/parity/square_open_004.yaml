# A 1 m square (left turns) from a random start, open.
# Scene square_open_004 (square / open), written by the evaluator; its task: square_open_004.task.yaml
robot: {x: -1.619, y: 0.585, yaw: -1.27}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
