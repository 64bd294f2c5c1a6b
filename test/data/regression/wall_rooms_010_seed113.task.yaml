behaviour: wall
family: rooms
duration_s: 60.0
params: {distance_m: 0.364}
score: {task: wall, distance_m: 0.364}
events: []
extra: {}
sim: {}
