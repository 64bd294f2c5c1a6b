behaviour: square
family: open
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [-0.127, -1.543]
  - [-0.018, -2.537]
  - [0.976, -2.429]
  - [0.867, -1.434]
  - [-0.127, -1.543]
