# A person walking at 0.16 m/s (distractor).
# Scene person_distractor_004_seed3 (as person_distractor_004 of seed 3) (person / distractor), written by the evaluator; its task: person_distractor_004_seed3.task.yaml
robot: {x: -2.142, y: 1.173, yaw: -0.868}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-1.496, 0.41, 3.0]
  - [-0.262, -0.379]
  - [0.065, -2.548]
  - [-1.502, -1.467, 3.026]
  speed: 0.163
  loop: false
others:
- path:
  - [-2.592, -1.314, 5.323]
  - [1.308, 0.119]
  - [2.424, -0.611]
  - [1.825, -1.702]
  speed: 0.347
  loop: false
