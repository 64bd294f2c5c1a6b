behaviour: obstacles
family: barn
duration_s: 90.0
params: {goal_x: 3.6, goal_y: -0.9}
score: {task: goal, goal_x: 3.6, goal_y: -0.9}
events: []
extra: {shortest_path_m: 6.263}
