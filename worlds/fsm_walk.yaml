# A 6 x 6 m room with a person who walks, stops and walks on: the demo's walk without its taps
# on the bumper (fsm.yaml), for tests and the evaluator that press the bumper themselves.
# The person starts 1.2 m ahead of the robot, walks away, stops for 8 s at each corner of a
# 3 m square, and loops.
robot: {x: -1.5, y: -1.5, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
person:
  path: [[-0.3, -1.5], [1.5, -1.5, 8.0], [1.5, 1.5, 8.0], [-1.5, 1.5, 8.0], [-1.5, -0.3, 8.0]]
  speed: 0.2
  loop: true
