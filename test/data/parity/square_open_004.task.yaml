behaviour: square
family: open
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [-1.619, 0.585]
  - [-1.322, -0.371]
  - [-0.367, -0.074]
  - [-0.664, 0.881]
  - [-1.619, 0.585]
