# A person walking at 0.24 m/s (distractor).
# Scene person_distractor_006_seed13 (as person_distractor_006 of seed 13) (person / distractor), written by the evaluator; its task: person_distractor_006_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -0.032, y: 0.347, yaw: -1.958}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-0.409, -0.579, 3.0]
  - [-0.357, -2.084, 4.214]
  - [-2.729, -1.475]
  - [-1.31, -0.966, 4.161]
  speed: 0.241
  loop: false
others:
- path:
  - [-2.327, -1.181, 1.076]
  - [1.125, -0.919]
  - [0.057, -0.33]
  - [-1.124, -1.624]
  - [-1.779, 0.217]
  speed: 0.311
  loop: false
