# A cluttered room: 4 walls and boxes, 0 table legs; the goal out of sight. Goal (4.05, 1.02); shortest free path 4.67 m.
# Scene obstacles_clutter_080 (obstacles / clutter), written by the evaluator; its task: obstacles_clutter_080.task.yaml
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
- - [-0.6, -2.25]
  - [5.4, -2.25]
  - [5.4, 2.25]
  - [-0.6, 2.25]
  - [-0.6, -2.25]
- - [1.838, -2.25]
  - [1.838, 1.032]
- - [1.838, 2.045]
  - [1.838, 2.25]
- - [3.863, -1.92]
  - [4.553, -1.92]
  - [4.553, -1.414]
  - [3.863, -1.414]
  - [3.863, -1.92]
- - [3.114, -1.611]
  - [3.709, -1.611]
  - [3.709, -1.241]
  - [3.114, -1.241]
  - [3.114, -1.611]
