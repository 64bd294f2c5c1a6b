# A 1 m square (left turns) from a random start, open.
# Scene square_open_003 (square / open), written by the evaluator; its task: square_open_003.task.yaml
robot: {x: 0.565, y: 1.898, yaw: -0.814}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
