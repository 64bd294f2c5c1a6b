# A cluttered room: 4 walls and boxes, 4 table legs; the goal out of sight. Goal (4.15, -0.86); shortest free path 5.08 m.
# Scene obstacles_clutter_019_seed3 (as obstacles_clutter_019 of seed 3) (obstacles / clutter), written by the evaluator; its task: obstacles_clutter_019_seed3.task.yaml
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
- - [-0.6, -2.25]
  - [5.4, -2.25]
  - [5.4, 2.25]
  - [-0.6, 2.25]
  - [-0.6, -2.25]
- - [1.435, -2.25]
  - [1.435, 0.403]
- - [1.435, 0.978]
  - [1.435, 2.25]
- - [2.139, -1.766]
  - [2.54, -1.766]
  - [2.54, -1.348]
  - [2.139, -1.348]
  - [2.139, -1.766]
- - [2.133, -1.505]
  - [2.724, -1.505]
  - [2.724, -1.002]
  - [2.133, -1.002]
  - [2.133, -1.505]
obstacles:
- {x: 1.269, y: 0.455, r: 0.025}
- {x: 1.269, y: 0.988, r: 0.025}
- {x: 1.802, y: 0.455, r: 0.025}
- {x: 1.802, y: 0.988, r: 0.025}
