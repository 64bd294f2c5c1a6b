# A 1 m square (left turns) from a random start, clutter.
# Scene square_clutter_017 (square / clutter), written by the evaluator; its task: square_clutter_017.task.yaml
robot: {x: 1.833, y: 2.05, yaw: -2.686}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
obstacles:
- {x: 1.318, y: 2.235, r: 0.153}
- {x: 2.471, y: 2.604, r: 0.147}
- {x: 2.654, y: 0.953, r: 0.203}
- {x: 0.844, y: 0.805, r: 0.139}
- {x: 2.739, y: 0.396, r: 0.224}
- {x: 0.335, y: 1.798, r: 0.117}
- {x: 1.835, y: 2.68, r: 0.147}
- {x: 2.537, y: 2.028, r: 0.057}
