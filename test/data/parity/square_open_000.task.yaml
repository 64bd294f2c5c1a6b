behaviour: square
family: open
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [1.438, 0.956]
  - [0.605, 0.402]
  - [1.159, -0.43]
  - [1.992, 0.123]
  - [1.438, 0.956]
