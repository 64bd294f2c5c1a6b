behaviour: obstacles
family: clutter
duration_s: 90.0
params: {goal_x: 4.151, goal_y: -0.863}
score: {task: goal, goal_x: 4.151, goal_y: -0.863}
events: []
extra: {shortest_path_m: 5.082}
