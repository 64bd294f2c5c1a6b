# The person walks into the robot from its left side (outside the follower's front window),
# so the only way the state machine can leave PERSON_FOLLOW is a real bump. The person walks
# a little behind the robot's centre, so that the square's first side leads away from them.
# They bump into the robot (bumps_into_robot): a person walks round it otherwise.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
person:
  path: [[-0.15, 2.0], [-0.15, -2.0]]
  speed: 0.25
  loop: false
  bumps_into_robot: true
