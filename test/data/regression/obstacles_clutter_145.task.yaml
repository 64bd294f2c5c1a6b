behaviour: obstacles
family: clutter
duration_s: 90.0
params: {goal_x: 4.562, goal_y: 1.157}
score: {task: goal, goal_x: 4.562, goal_y: 1.157}
events: []
extra: {shortest_path_m: 6.12}
