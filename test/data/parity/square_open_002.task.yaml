behaviour: square
family: open
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [-0.949, -2.092]
  - [-1.441, -1.221]
  - [-2.311, -1.714]
  - [-1.819, -2.584]
  - [-0.949, -2.092]
