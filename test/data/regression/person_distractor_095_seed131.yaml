# A person walking at 0.15 m/s (distractor).
# Scene person_distractor_095 (person / distractor), written by the evaluator; its task: person_distractor_095.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -0.76, y: 0.768, yaw: -1.321}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-0.513, -0.201, 3.0]
  - [-0.12, -1.38]
  - [-1.736, -1.587]
  - [0.15, 0.711]
  speed: 0.147
  loop: false
others:
- path:
  - [1.753, -0.815, 7.901]
  - [-2.54, -0.528]
  - [-2.216, -2.09]
  speed: 0.316
  loop: false
