# A 7-wall room followed at 0.39 m, with an obstacle 0.24 m off a wall (too narrow to pass).
# Scene wall_rooms_002 (wall / rooms), written by the evaluator; its task: wall_rooms_002.task.yaml
robot: {x: 0.34, y: 0.039, yaw: -0.167}
walls:
- - [2.518, 1.318]
  - [1.801, 3.551]
  - [-0.439, 3.928]
  - [-0.742, 2.164]
  - [-1.737, 1.914]
  - [-2.487, 0.115]
  - [3.035, -0.815]
  - [2.518, 1.318]
obstacles:
- {x: 2.429, y: 0.289, r: 0.089}
