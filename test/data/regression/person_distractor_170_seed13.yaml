# A person walking at 0.20 m/s (distractor).
# Scene person_distractor_170 (person / distractor), written by the evaluator; its task: person_distractor_170.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 0.002, y: -1.158, yaw: 0.282}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.962, -0.88, 3.0]
  - [0.456, 0.661, 2.059]
  - [2.024, 0.5]
  - [1.318, 1.544]
  - [3.177, 2.502]
  - [2.477, 0.068, 5.901]
  speed: 0.204
  loop: false
others:
- path:
  - [1.72, -2.307, 1.577]
  - [2.283, 1.149]
  - [0.866, 1.241]
  - [1.073, -1.155]
  speed: 0.236
  loop: false
