# A person stands close in front of the robot (0.45 m, nearer than the follower's 0.8 m), so
# the follower backs off, and a post (10 cm across) stands 0.15 m behind the robot's back. The
# Neato misses most beams, so most scans hold no return from the post: the follower backed
# into it on the scans that did not. (A post thinner than this can stand on beams the Neato
# misses for the whole run: seen never, it cannot be kept clear of.)
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
obstacles:
  - {x: -0.37, y: 0.0, r: 0.05}
person:
  path: [[0.45, 0.0]]
  speed: 0.0
