# A person walking at 0.27 m/s (distractor).
# Scene person_distractor_074_seed13 (as person_distractor_074 of seed 13) (person / distractor), written by the evaluator; its task: person_distractor_074_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 0.852, y: 1.923, yaw: -2.355}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.146, 1.215, 3.0]
  - [0.384, -0.267]
  - [1.292, 0.627]
  - [0.186, 1.662]
  speed: 0.266
  loop: false
others:
- path:
  - [-1.578, 1.778, 0.165]
  - [1.028, -0.194]
  - [1.14, -1.642]
  speed: 0.289
  loop: false
