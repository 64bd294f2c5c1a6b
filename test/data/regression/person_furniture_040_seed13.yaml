# A person walking at 0.10 m/s (furniture).
# Scene person_furniture_040_seed13 (as person_furniture_040 of seed 13) (person / furniture), written by the evaluator; its task: person_furniture_040_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -0.559, y: 2.759, yaw: -2.912}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-1.533, 2.532, 3.0]
  - [-0.898, 0.376]
  - [-0.974, -1.829, 3.445]
  - [1.038, -0.033, 2.558]
  speed: 0.103
  loop: false
obstacles:
- {x: -1.272, y: 3.399, r: 0.101}
- {x: -0.545, y: -2.773, r: 0.189}
- {x: -0.568, y: 1.697, r: 0.195}
- {x: -1.482, y: 3.177, r: 0.128}
- {x: -1.579, y: 3.434, r: 0.14}
- {x: 1.728, y: -0.464, r: 0.142}
- {x: 0.353, y: 0.658, r: 0.185}
- {x: 1.362, y: -0.658, r: 0.07}
