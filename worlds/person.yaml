# A 6 x 6 m room with a person walking a slow loop at 0.2 m/s. The person stands 1 m in front
# of the robot for 3 s (time to find them: a person waits for the robot before walking off),
# then walks away from it and round a 3.6 x 3.6 m loop (1.2 m from the walls).
robot: {x: -1.5, y: 0.0, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
person:
  path: [[-0.5, 0.0, 3.0], [1.8, 0.0], [1.8, 1.8], [-1.8, 1.8], [-1.8, -1.8], [-0.5, -1.8]]
  speed: 0.2
  loop: true
  leg_radius: 0.06
  leg_separation: 0.25
