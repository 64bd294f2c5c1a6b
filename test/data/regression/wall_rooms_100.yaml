# A 8-wall room followed at 0.32 m, with an obstacle 0.10 m off a wall (too narrow to pass).
# Scene wall_rooms_100 (wall / rooms), written by the evaluator; its task: wall_rooms_100.task.yaml
robot: {x: 0.296, y: 0.782, yaw: 2.311}
walls:
- - [-1.414, 3.124]
  - [-3.678, 1.441]
  - [-2.098, -0.049]
  - [-2.104, -0.869]
  - [-2.713, -1.918]
  - [0.446, -3.937]
  - [2.028, -2.657]
  - [2.472, -1.134]
  - [-1.414, 3.124]
obstacles:
- {x: -2.859, y: 0.974, r: 0.117}
