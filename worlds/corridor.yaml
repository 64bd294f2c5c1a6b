# A loop-shaped corridor 1.6 m wide for wall following, with inside and outside corners.
# The outer wall is an L-shaped building outline (6 corners, one of them re-entrant); the inner
# wall is an island parallel to it, so the corridor goes round and round. Going anticlockwise
# with the outer wall on the right, a follower meets 5 turns left (outer wall's convex corners,
# inside corners for it) and 1 turn right (the re-entrant corner) per lap.
# The robot starts in the bottom straight, 0.8 m from each wall, facing +x.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
  # outer wall
  - [[-2.0, -0.8], [6.0, -0.8], [6.0, 6.8], [2.2, 6.8], [2.2, 3.8], [-2.0, 3.8], [-2.0, -0.8]]
  # inner island
  - [[-0.4, 0.8], [4.4, 0.8], [4.4, 5.2], [3.8, 5.2], [3.8, 2.2], [-0.4, 2.2], [-0.4, 0.8]]
