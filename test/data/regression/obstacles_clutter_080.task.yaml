behaviour: obstacles
family: clutter
duration_s: 90.0
params: {goal_x: 4.05, goal_y: 1.016}
score: {task: goal, goal_x: 4.05, goal_y: 1.016}
events: []
extra: {shortest_path_m: 4.671}
