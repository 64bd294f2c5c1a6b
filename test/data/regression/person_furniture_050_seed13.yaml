# A person walking at 0.20 m/s (furniture).
# Scene person_furniture_050_seed13 (as person_furniture_050 of seed 13) (person / furniture), written by the evaluator; its task: person_furniture_050_seed13.task.yaml
# It was run with neato_sim's dropouts:=surface: add them to sim.launch
robot: {x: -2.48, y: 1.844, yaw: 0.504}
walls:
- - [-4.0, -4.0]
  - [4.0, -4.0]
  - [4.0, 4.0]
  - [-4.0, 4.0]
  - [-4.0, -4.0]
person:
  path:
  - [-1.605, 2.327, 3.0]
  - [-0.473, 0.416]
  - [-2.142, -0.129]
  - [-1.155, -0.957, 5.965]
  speed: 0.2
  loop: false
obstacles:
- {x: -1.72, y: 3.312, r: 0.196}
- {x: -2.895, y: 0.431, r: 0.025}
- {x: -3.127, y: 0.929, r: 0.19}
- {x: -0.403, y: -1.145, r: 0.166}
- {x: -1.198, y: 3.218, r: 0.045}
- {x: -0.207, y: -0.288, r: 0.048}
- {x: -0.01, y: -0.913, r: 0.248}
- {x: -1.809, y: 2.81, r: 0.025}
