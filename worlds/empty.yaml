# Nothing at all: every beam is a missing return. For kinematics tests.
robot: {x: 0.0, y: 0.0, yaw: 0.0}
