# A 6 x 6 m room with a person who walks, stops and walks on, for the state machine demo.
# The person starts 1.2 m ahead of the robot and waits 3 s for it, walks off, and twice a lap
# stops for 3 s and taps the robot's bumper with a foot as soon as the robot is within 1 m
# (`taps`): then walks on straight ahead, out of the way of the square (its first side goes
# straight on, then it turns left, away from the person's path). So the demo tells its whole
# story by itself: follow, bump, square, follow again. fsm_walk.yaml is a walk without taps.
robot: {x: -2.0, y: -1.5, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
person:
  path: [[-0.8, -1.5, 3.0], [0.0, -1.5, 4.0], [2.0, -1.5], [2.0, 1.5, 5.0], [0.0, 1.5, 4.0],
         [-2.0, 1.5], [-2.0, -0.3, 5.0]]
  speed: 0.2
  loop: true
  taps: [1, 4]
