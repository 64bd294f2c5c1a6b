# A person walking at 0.24 m/s (distractor).
# Scene person_distractor_018 (person / distractor), written by the evaluator; its task: person_distractor_018.task.yaml
robot: {x: 0.907, y: 1.945, yaw: -2.439}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.143, 1.299, 3.0]
  - [0.421, -0.047]
  - [1.65, -0.783]
  - [-0.279, -1.031]
  speed: 0.237
  loop: false
others:
- path:
  - [-0.735, 3.139, 0.234]
  - [0.964, -0.588]
  - [2.262, -0.633]
  - [1.709, -2.716]
  speed: 0.366
  loop: false
