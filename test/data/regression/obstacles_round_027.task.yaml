behaviour: obstacles
family: round
duration_s: 90.0
params: {goal_x: 4.036, goal_y: -0.083}
score: {task: goal, goal_x: 4.036, goal_y: -0.083}
events: []
extra: {shortest_path_m: 4.464}
