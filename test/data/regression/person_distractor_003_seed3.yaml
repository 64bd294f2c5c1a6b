# A person walking at 0.20 m/s (distractor).
# Scene person_distractor_003_seed3 (as person_distractor_003 of seed 3) (person / distractor), written by the evaluator; its task: person_distractor_003_seed3.task.yaml
robot: {x: -1.317, y: -2.453, yaw: 1.467}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-1.213, -1.458, 3.0]
  - [-0.035, -0.208, 5.013]
  - [1.183, -0.673]
  - [1.444, 1.476]
  - [1.024, 3.01]
  speed: 0.196
  loop: false
others:
- path:
  - [0.702, -2.265, 0.556]
  - [-3.113, -0.507]
  - [-1.23, 0.969]
  - [0.16, -0.253]
  speed: 0.394
  loop: false
