behaviour: wall
family: rooms
duration_s: 60.0
params: {distance_m: 0.395}
score: {task: wall, distance_m: 0.395}
events: []
extra: {}
sim: {}
