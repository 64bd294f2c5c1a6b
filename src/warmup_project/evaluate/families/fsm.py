"""State-machine scenes: the demo's room and walker, the bumper pressed at random times.

A press may come while the robot follows (a square must follow, then following again, the
person found again; the machine is run with fsm.launch's search window, PARAMS),
or while it drives the square, even during a turn (the machine ignores it: only the
active controller listens). PRESSES presses at least MIN_SPACING_S apart.
"""
import os

import yaml

from warmup_project.evaluate.scene import Scene
from warmup_project.world import resolve_world_path

PRESSES = (1, 3)
FIRST_S = (6.0, 20.0)
MIN_SPACING_S = 8.0
SPACING_S = (8.0, 30.0)
SQUARE_ALLOWANCE_S = 40.0       # time left after the last press for a square and a return
DURATION_S = 120.0
# the machine as fsm.launch runs it: after a square the person may be anywhere, and the
# follower looks for them all round (its search_bearing_rad and search_range_m args)
PARAMS = {'follow/window_bearing_rad': 3.14, 'follow/window_range_m': 3.5}


def _scene(rng, index):
    with open(resolve_world_path('fsm_walk')) as f:
        world = yaml.safe_load(f)
    t = rng.uniform(*FIRST_S)
    presses = []
    for _ in range(rng.randint(*PRESSES)):
        if t > DURATION_S - SQUARE_ALLOWANCE_S:
            break
        presses.append(t)
        t += max(MIN_SPACING_S, rng.uniform(*SPACING_S))
    return Scene('fsm_bumps_%03d' % index, 'fsm', 'bumps', world, DURATION_S, params=PARAMS,
                 events=[{'at_s': p, 'press_bump': True} for p in presses],
                 comment='The demo world (%s), the bumper pressed at %s s.' % (
                     os.path.basename(resolve_world_path('fsm_walk')),
                     ', '.join('%.1f' % p for p in presses)))


FAMILIES = {'bumps': _scene}
