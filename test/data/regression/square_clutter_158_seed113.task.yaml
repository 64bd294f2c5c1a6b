behaviour: square
family: clutter
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [-1.938, 0.758]
  - [-1.299, -0.011]
  - [-0.53, 0.628]
  - [-1.169, 1.397]
  - [-1.938, 0.758]
sim: {}
