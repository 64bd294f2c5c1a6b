# A person walking at 0.15 m/s (distractor).
# Scene person_distractor_026_seed53 (as person_distractor_026 of seed 53) (person / distractor), written by the evaluator; its task: person_distractor_026_seed53.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 2.349, y: -0.029, yaw: -2.648}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.468, -0.503, 3.0]
  - [0.143, -0.522]
  - [-1.817, -1.333]
  - [-2.072, 0.133]
  - [-0.505, 2.046]
  - [1.925, 2.557]
  - [1.615, 1.069]
  speed: 0.147
  loop: false
others:
- path:
  - [2.0, -2.186, 0.466]
  - [0.004, 0.678]
  - [2.691, 1.09]
  - [1.006, 3.144]
  speed: 0.261
  loop: false
