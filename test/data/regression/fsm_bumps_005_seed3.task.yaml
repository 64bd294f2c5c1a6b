behaviour: fsm
family: bumps
duration_s: 120.0
params: {}
score: {}
events:
- {at_s: 7.218, press_bump: true}
- {at_s: 22.472, press_bump: true}
extra: {}
