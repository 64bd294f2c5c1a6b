behaviour: fsm
family: bumps
duration_s: 120.0
params: {follow/window_bearing_rad: 3.14, follow/window_range_m: 3.5}
score: {}
events:
- {at_s: 17.816, press_bump: true}
- {at_s: 43.797, press_bump: true}
- {at_s: 71.129, press_bump: true}
extra: {}
sim: {}
