behaviour: fsm
family: bumps
duration_s: 120.0
params: {follow/window_bearing_rad: 3.14, follow/window_range_m: 3.5}
score: {}
events:
- {at_s: 7.218, press_bump: true}
- {at_s: 22.472, press_bump: true}
extra: {}
