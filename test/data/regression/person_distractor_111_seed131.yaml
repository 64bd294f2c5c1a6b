# A person walking at 0.22 m/s (distractor).
# Scene person_distractor_111 (person / distractor), written by the evaluator; its task: person_distractor_111.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 2.04, y: -0.929, yaw: 2.685}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.142, -0.487, 3.0]
  - [1.477, 2.448, 4.946]
  - [0.636, 1.534]
  - [2.19, 0.57]
  - [0.318, -0.347, 2.982]
  speed: 0.218
  loop: false
others:
- path:
  - [-0.368, -1.605, 1.762]
  - [1.449, 1.222]
  - [0.052, 0.887]
  - [-1.893, 1.276]
  speed: 0.339
  loop: false
