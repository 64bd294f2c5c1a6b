# A 6-wall room followed at 0.36 m, with a 0.19 m gap and an obstacle 0.13 m off a wall (too narrow to pass).
# Scene wall_rooms_010 (wall / rooms), written by the evaluator; its task: wall_rooms_010.task.yaml
robot: {x: -0.787, y: 0.21, yaw: -2.088}
walls:
- - [2.832, -0.407]
  - [2.689, 0.31]
  - [1.529, 3.575]
  - [0.093, 2.491]
  - [-2.299, -1.711]
  - [0.808, -1.878]
  - [3.08, -1.642]
  - [2.869, -0.592]
obstacles:
- {x: -1.08, y: -1.532, r: 0.117}
