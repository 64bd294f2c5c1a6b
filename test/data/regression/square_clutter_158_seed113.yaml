# A 1 m square (left turns) from a random start, clutter.
# Scene square_clutter_158 (square / clutter), written by the evaluator; its task: square_clutter_158.task.yaml
robot: {x: -1.938, y: 0.758, yaw: -0.877}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
obstacles:
- {x: -1.026, y: 0.771, r: 0.067}
- {x: -2.201, y: -0.291, r: 0.19}
- {x: -2.105, y: 1.685, r: 0.134}
- {x: -0.963, y: 2.215, r: 0.168}
- {x: -1.921, y: 1.386, r: 0.143}
- {x: -2.557, y: 1.412, r: 0.192}
- {x: -1.227, y: -0.593, r: 0.243}
