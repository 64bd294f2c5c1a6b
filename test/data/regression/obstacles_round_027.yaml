# 8 round obstacles, one dead ahead. Goal (4.04, -0.08); shortest free path 4.46 m.
# Scene obstacles_round_027 (obstacles / round), written by the evaluator; its task: obstacles_round_027.task.yaml
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
- - [-1.0, -2.5]
  - [5.036, -2.5]
  - [5.036, 2.5]
  - [-1.0, 2.5]
  - [-1.0, -2.5]
obstacles:
- {x: 1.002, y: -0.02, r: 0.237}
- {x: 4.045, y: -1.346, r: 0.224}
- {x: 2.732, y: 1.408, r: 0.083}
- {x: 1.398, y: -0.228, r: 0.109}
- {x: 4.335, y: 1.291, r: 0.169}
- {x: 2.924, y: -1.32, r: 0.157}
- {x: 0.505, y: 1.448, r: 0.139}
- {x: 1.518, y: -1.019, r: 0.23}
