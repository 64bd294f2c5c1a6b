behaviour: square
family: open
duration_s: 45.0
params: {side_m: 1.0}
score: {task: square, side_m: 1.0}
events: []
extra:
  square_path:
  - [0.565, 1.898]
  - [1.252, 1.171]
  - [1.979, 1.857]
  - [1.292, 2.584]
  - [0.565, 1.898]
