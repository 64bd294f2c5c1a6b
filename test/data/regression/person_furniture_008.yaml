# A person walking at 0.15 m/s (furniture).
# Scene person_furniture_008 (person / furniture), written by the evaluator; its task: person_furniture_008.task.yaml
robot: {x: -2.549, y: -2.15, yaw: 1.629}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-2.607, -1.152, 3.0]
  - [-0.033, -0.515]
  - [0.462, 1.495]
  - [2.214, 2.655]
  speed: 0.146
  loop: false
obstacles:
- {x: -2.142, y: -2.912, r: 0.151}
- {x: -2.176, y: -3.109, r: 0.227}
- {x: -3.648, y: -1.025, r: 0.17}
- {x: -2.202, y: -0.24, r: 0.169}
- {x: -0.271, y: 1.924, r: 0.119}
- {x: -1.927, y: -3.033, r: 0.185}
