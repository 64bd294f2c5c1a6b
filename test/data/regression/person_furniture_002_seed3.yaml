# A person walking at 0.28 m/s (furniture).
# Scene person_furniture_002_seed3 (as person_furniture_002 of seed 3) (person / furniture), written by the evaluator; its task: person_furniture_002_seed3.task.yaml
robot: {x: 1.968, y: 0.415, yaw: -2.201}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.379, -0.393, 3.0]
  - [1.118, 0.92, 5.788]
  - [3.107, 1.608]
  - [2.542, -1.23, 4.262]
  speed: 0.277
  loop: false
obstacles:
- {x: 3.329, y: -1.47, r: 0.111}
- {x: 2.608, y: 2.044, r: 0.074}
- {x: 3.005, y: -2.125, r: 0.132}
- {x: 0.649, y: -1.218, r: 0.168}
- {x: 1.446, y: 1.968, r: 0.081}
- {x: 3.005, y: -2.045, r: 0.226}
- {x: 3.487, y: -0.857, r: 0.057}
