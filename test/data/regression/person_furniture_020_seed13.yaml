# A person walking at 0.28 m/s (furniture).
# Scene person_furniture_020_seed13 (as person_furniture_020 of seed 13) (person / furniture), written by the evaluator; its task: person_furniture_020_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -2.348, y: 0.966, yaw: 2.547}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-3.176, 1.527, 3.0]
  - [-2.801, 0.006, 3.356]
  - [-0.661, -1.564]
  - [0.67, -0.809, 4.425]
  - [-1.374, -0.585]
  - [-1.922, -2.763, 4.475]
  speed: 0.278
  loop: false
obstacles:
- {x: 1.478, y: -0.249, r: 0.073}
- {x: -1.45, y: -0.046, r: 0.059}
- {x: -2.004, y: 0.34, r: 0.247}
- {x: -2.883, y: -1.726, r: 0.245}
