# A person walking at 0.23 m/s (distractor).
# Scene person_distractor_025 (person / distractor), written by the evaluator; its task: person_distractor_025.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 1.225, y: -0.375, yaw: -2.602}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.367, -0.888, 3.0]
  - [-0.361, 1.172]
  - [1.073, 0.645]
  - [0.085, -1.433, 3.124]
  speed: 0.233
  loop: false
others:
- path:
  - [0.499, -2.563, 6.342]
  - [0.125, 0.72]
  - [-0.54, -0.307]
  speed: 0.327
  loop: false
