# A person walking at 0.20 m/s (furniture).
# Scene person_furniture_022 (person / furniture), written by the evaluator; its task: person_furniture_022.task.yaml
robot: {x: 1.06, y: -2.64, yaw: -2.837}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.106, -2.94, 3.0]
  - [-1.615, -3.028]
  - [-3.116, -1.181]
  - [-1.215, -1.242]
  - [-0.897, 0.513]
  - [-1.975, -0.095, 3.025]
  speed: 0.198
  loop: false
obstacles:
- {x: 2.075, y: -2.109, r: 0.239}
- {x: -0.284, y: -0.308, r: 0.119}
- {x: -0.177, y: -3.894, r: 0.053}
- {x: 0.743, y: -2.095, r: 0.1}
- {x: 0.231, y: -2.278, r: 0.075}
