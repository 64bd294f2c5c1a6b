# A 1 m square (left turns) from a random start, open.
# Scene square_open_000 (square / open), written by the evaluator; its task: square_open_000.task.yaml
robot: {x: 1.438, y: 0.956, yaw: -2.555}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
