# The obstacles world (worlds/obstacles.yaml, obstacle_avoid.test's), copied: goal (3.5, 0.0).
# Scene obstacles_world_seed15, noise seed 15; its task: obstacles_world_seed15.task.yaml
robot: {x: 0.0, y: 0.0, yaw: 0.0}
obstacles:
  - {x: 1.0, y: 0.0, r: 0.15}
  - {x: 1.5, y: 0.7, r: 0.15}
  - {x: 1.6, y: -0.6, r: 0.2}
  - {x: 2.3, y: 0.2, r: 0.15}
  - {x: 2.6, y: -0.9, r: 0.15}
  - {x: 2.8, y: 0.9, r: 0.12}
  - {x: 0.8, y: -1.1, r: 0.15}
  - {x: 0.9, y: 1.2, r: 0.15}
