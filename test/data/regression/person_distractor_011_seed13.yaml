# A person walking at 0.15 m/s (distractor).
# Scene person_distractor_011_seed13 (as person_distractor_011 of seed 13) (person / distractor), written by the evaluator; its task: person_distractor_011_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 0.398, y: 0.104, yaw: 1.675}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.294, 1.099, 3.0]
  - [1.864, 0.73, 5.398]
  - [0.337, -0.422, 3.372]
  - [1.095, 2.051, 5.045]
  - [-0.691, 0.631]
  - [-2.256, -0.802]
  speed: 0.154
  loop: false
others:
- path:
  - [2.241, 1.878, 2.24]
  - [-1.742, 1.163]
  - [-1.72, -0.868]
  - [1.137, -1.721]
  - [1.591, -0.26]
  speed: 0.337
  loop: false
