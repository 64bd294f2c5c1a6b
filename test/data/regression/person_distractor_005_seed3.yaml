# A person walking at 0.17 m/s (distractor).
# Scene person_distractor_005_seed3 (as person_distractor_005 of seed 3) (person / distractor), written by the evaluator; its task: person_distractor_005_seed3.task.yaml
robot: {x: 0.194, y: 3.142, yaw: -1.143}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [0.609, 2.232, 3.0]
  - [-0.689, 1.734]
  - [-3.135, 2.101]
  - [-1.37, -0.148]
  - [-1.261, -1.372]
  speed: 0.168
  loop: false
others:
- path:
  - [2.714, 2.52, 0.701]
  - [-0.684, 0.162]
  - [1.06, -0.097]
  - [0.8, 1.421]
  speed: 0.392
  loop: false
