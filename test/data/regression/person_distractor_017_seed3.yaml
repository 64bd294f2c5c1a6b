# A person walking at 0.27 m/s (distractor).
# Scene person_distractor_017_seed3 (as person_distractor_017 of seed 3) (person / distractor), written by the evaluator; its task: person_distractor_017_seed3.task.yaml
robot: {x: 2.04, y: 0.268, yaw: -2.824}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [1.09, -0.044, 3.0]
  - [-0.788, -0.667]
  - [-2.094, -0.146, 3.667]
  - [-2.342, -1.514]
  speed: 0.268
  loop: false
others:
- path:
  - [-0.698, 0.948, 5.323]
  - [0.315, -1.878]
  - [-0.911, -2.038]
  speed: 0.44
  loop: false
