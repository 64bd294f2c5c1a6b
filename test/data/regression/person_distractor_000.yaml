# A person walking at 0.25 m/s (distractor).
# Scene person_distractor_000 (person / distractor), written by the evaluator; its task: person_distractor_000.task.yaml
robot: {x: 1.4, y: -1.26, yaw: 2.374}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.68, -0.565, 3.0]
  - [-0.618, -0.544]
  - [-1.936, -2.273]
  - [0.576, -2.138]
  - [0.924, -0.806]
  - [2.124, -0.602, 3.838]
  - [1.942, -2.524]
  speed: 0.254
  loop: false
others:
- path:
  - [0.78, 1.37, 7.624]
  - [-0.659, -1.306]
  - [1.215, -1.758]
  - [1.874, 0.286]
  - [2.795, 1.316]
  speed: 0.359
  loop: false
