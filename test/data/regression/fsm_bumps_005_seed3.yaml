# The demo world (fsm_walk.yaml), the bumper pressed at 7.2, 22.5 s.
# Scene fsm_bumps_005 (fsm / bumps), written by the evaluator; its task: fsm_bumps_005.task.yaml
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
