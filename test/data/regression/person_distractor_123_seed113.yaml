# A person walking at 0.26 m/s (distractor).
# Scene person_distractor_123 (person / distractor), written by the evaluator; its task: person_distractor_123.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 0.034, y: 1.565, yaw: -0.247}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.003, 1.321, 3.0]
  - [2.421, 1.329]
  - [1.363, 2.472]
  - [0.052, 0.514]
  - [1.354, -2.062]
  speed: 0.265
  loop: false
others:
- path:
  - [1.737, 2.766, 3.393]
  - [1.039, -0.319]
  - [-0.679, -1.72]
  - [0.096, 0.934]
  - [0.537, 3.17]
  speed: 0.203
  loop: false
