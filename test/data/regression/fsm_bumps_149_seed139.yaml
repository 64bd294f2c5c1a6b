# The demo world (fsm_walk.yaml), the bumper pressed at 17.8, 43.8, 71.1 s.
# Scene fsm_bumps_149_seed139 (as fsm_bumps_149 of seed 139) (fsm / bumps), written by the evaluator; its task: fsm_bumps_149_seed139.task.yaml
robot: {x: -1.5, y: -1.5, yaw: 0.0}
walls:
- - [-3.0, -3.0]
  - [3.0, -3.0]
  - [3.0, 3.0]
  - [-3.0, 3.0]
  - [-3.0, -3.0]
person:
  path:
  - [-0.3, -1.5]
  - [1.5, -1.5, 8.0]
  - [1.5, 1.5, 8.0]
  - [-1.5, 1.5, 8.0]
  - [-1.5, -0.3, 8.0]
  speed: 0.2
  loop: true
