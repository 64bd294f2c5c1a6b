behaviour: wall
family: rooms
duration_s: 60.0
params: {distance_m: 0.316}
score: {task: wall, distance_m: 0.316}
events: []
extra: {}
