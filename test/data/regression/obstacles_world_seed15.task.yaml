behaviour: obstacles
family: committed
duration_s: 60.0
params: {goal_x: 3.5, goal_y: 0.0, goal_tolerance_m: 0.1}
score: {task: goal, goal_x: 3.5, goal_y: 0.0}
events: []
extra: {}
