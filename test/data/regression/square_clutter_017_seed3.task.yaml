behaviour: square
family: clutter
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [1.833, 2.05]
  - [0.936, 1.61]
  - [1.376, 0.712]
  - [2.274, 1.152]
  - [1.833, 2.05]
sim: {}
