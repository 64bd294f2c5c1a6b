# A person walking at 0.18 m/s (furniture).
# Scene person_furniture_019_seed3 (as person_furniture_019 of seed 3) (person / furniture), written by the evaluator; its task: person_furniture_019_seed3.task.yaml
robot: {x: 0.468, y: 0.238, yaw: 0.028}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.467, 0.267, 3.0]
  - [1.526, -1.357]
  - [-0.143, 0.149]
  - [-1.238, 1.077]
  speed: 0.177
  loop: false
obstacles:
- {x: -1.149, y: -0.318, r: 0.078}
- {x: 2.437, y: 0.565, r: 0.186}
- {x: 2.486, y: -0.084, r: 0.182}
- {x: -0.923, y: 2.021, r: 0.035}
- {x: -1.846, y: 0.996, r: 0.095}
