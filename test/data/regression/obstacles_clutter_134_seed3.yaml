# A cluttered room: 4 walls and boxes, 8 table legs; the goal out of sight. Goal (4.09, -1.10); shortest free path 4.86 m.
# Scene obstacles_clutter_134_seed3 (as obstacles_clutter_134 of seed 3) (obstacles / clutter), written by the evaluator; its task: obstacles_clutter_134_seed3.task.yaml
robot: {x: 0.0, y: 0.0, yaw: 0.0}
walls:
- - [-0.6, -2.25]
  - [5.4, -2.25]
  - [5.4, 2.25]
  - [-0.6, 2.25]
  - [-0.6, -2.25]
- - [2.638, -2.25]
  - [2.638, 0.082]
- - [2.638, 0.835]
  - [2.638, 2.25]
- - [1.713, 0.664]
  - [2.127, 0.664]
  - [2.127, 1.405]
  - [1.713, 1.405]
  - [1.713, 0.664]
- - [2.466, 0.529]
  - [3.121, 0.529]
  - [3.121, 1.183]
  - [2.466, 1.183]
  - [2.466, 0.529]
obstacles:
- {x: -0.294, y: 0.969, r: 0.025}
- {x: -0.294, y: 1.504, r: 0.025}
- {x: 0.242, y: 0.969, r: 0.025}
- {x: 0.242, y: 1.504, r: 0.025}
- {x: 4.152, y: 0.706, r: 0.025}
- {x: 4.152, y: 1.575, r: 0.025}
- {x: 5.02, y: 0.706, r: 0.025}
- {x: 5.02, y: 1.575, r: 0.025}
