# Four thin posts round the robot, each 1 m (front, left), 1.5 m (right) or 2 m (back) from the
# LASER (0.1016 m behind the robot's centre), for the scan-convention rostest: front reads at
# index 0, left at 90, back at 180, right at 270.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 0.8984, y: 0.0, r: 0.05}     # front: 1.0 m ahead of the laser
  - {x: -0.1016, y: 1.0, r: 0.05}    # left
  - {x: -2.1016, y: 0.0, r: 0.05}    # back
  - {x: -0.1016, y: -1.5, r: 0.05}   # right
