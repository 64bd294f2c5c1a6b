# A person walking at 0.43 m/s (fast).
# Scene person_fast_092_seed139 (as person_fast_092 of seed 139) (person / fast), written by the evaluator; its task: person_fast_092_seed139.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: 1.501, y: -0.19, yaw: -0.704}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [2.263, -0.838, 3.0]
  - [2.728, 0.455, 6.776]
  - [1.311, -0.691, 7.892]
  - [0.919, 1.314, 5.829]
  - [0.488, 0.152, 5.482]
  - [2.524, -0.678, 7.423]
  speed: 0.433
  loop: false
