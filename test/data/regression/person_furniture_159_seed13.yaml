# A person walking at 0.27 m/s (furniture).
# Scene person_furniture_159_seed13 (as person_furniture_159 of seed 13) (person / furniture), written by the evaluator; its task: person_furniture_159_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -1.778, y: 0.043, yaw: 0.315}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-0.827, 0.353, 3.0]
  - [-1.544, -1.737]
  - [0.051, -2.105, 2.749]
  - [-1.307, 0.416]
  speed: 0.271
  loop: false
obstacles:
- {x: 0.657, y: -1.605, r: 0.085}
- {x: -2.243, y: -2.099, r: 0.178}
- {x: -1.963, y: -2.258, r: 0.1}
- {x: -2.58, y: -0.422, r: 0.211}
- {x: 0.14, y: 0.163, r: 0.186}
- {x: -2.445, y: 0.46, r: 0.189}
