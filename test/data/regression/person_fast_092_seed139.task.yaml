behaviour: person
family: fast
duration_s: 60.0
params: {}
score: {task: person}
events: []
extra: {}
sim: {dropouts: surface}
