behaviour: obstacles
family: clutter
duration_s: 90.0
params: {goal_x: 4.093, goal_y: -1.098}
score: {task: goal, goal_x: 4.093, goal_y: -1.098}
events: []
extra: {shortest_path_m: 4.863}
