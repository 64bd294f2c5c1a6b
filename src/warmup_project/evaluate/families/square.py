"""Square scenes: a 1 m square from a random start, in the open, near a wall, among clutter.

Every scene's square (the path of the centre, turning left, plus the body's radius and
SWEEP_MARGIN_M) clears every wall and obstacle: the square is drivable as planned, and a
closure error is the controller's. Room: ROOM_M square, walls round it.
"""
import math

from warmup_project.evaluate.families.common import (
    ROBOT_R, box, obstacle_dicts, path_clearance, redraw, robot_pose, segments_of)
from warmup_project.evaluate.scene import Scene
from warmup_project.geometry import rotate

SIDE_M = 1.0
ROOM_M = 6.0
SWEEP_MARGIN_M = 0.05       # the body's sweep clears everything by at least this
NEAR_WALL_M = (0.2, 0.35)   # near_wall: the body's gap to the wall beside the first side
CLUTTER_COUNT = (4, 10)
CLUTTER_R_M = (0.04, 0.25)
CLUTTER_GAP_M = (0.05, 0.6)   # clutter: a body gap this wide from the sweep (near, not on it)
DURATION_S = 45.0


def square_corners(x, y, yaw, side_m=SIDE_M):
    """The centre's path: start, three corners, back to the start (turning left)."""
    pts = [(x, y)]
    for k in range(4):
        h = yaw + k * math.pi / 2.0
        px, py = pts[-1]
        pts.append((px + side_m * math.cos(h), py + side_m * math.sin(h)))
    return pts


def _scene(rng, index, family, obstacles=()):
    half = ROOM_M / 2.0
    walls = [box(-half, -half, half, half)]
    segs = segments_of(walls)

    def draw():
        yaw = rng.uniform(-math.pi, math.pi)
        if family == 'near_wall':
            # the first side runs along a wall on the right, the square turns away from it
            wall_side = rng.randrange(4)
            yaw = wall_side * math.pi / 2.0
            gap = rng.uniform(*NEAR_WALL_M) + ROBOT_R
            along = rng.uniform(-half + 1.0, half - 2.0)
            # the wall on the robot's right: -y side when heading +x, and so on round the room
            x, y = along, -half + gap
            x, y = rotate(yaw, (x, y))
        else:
            x, y = rng.uniform(-half + 0.5, half - 0.5), rng.uniform(-half + 0.5, half - 0.5)
        path = square_corners(x, y, yaw)
        obs = []
        if family == 'clutter':
            for _ in range(rng.randint(*CLUTTER_COUNT)):
                for _ in range(50):
                    r = rng.uniform(*CLUTTER_R_M)
                    o = (rng.uniform(-half + r, half - r), rng.uniform(-half + r, half - r), r)
                    gap = path_clearance(path, [], [o]) - ROBOT_R
                    if CLUTTER_GAP_M[0] <= gap <= CLUTTER_GAP_M[1] and all(
                            math.hypot(o[0] - a, o[1] - b) > r + c for a, b, c in obs):
                        obs.append(o)
                        break
        if path_clearance(path, segs, obs) < ROBOT_R + SWEEP_MARGIN_M:
            return None
        world = {'robot': robot_pose(x, y, yaw), 'walls': walls}
        if obs:
            world['obstacles'] = obstacle_dicts(obs)
        return Scene('square_%s_%03d' % (family, index), 'square', family, world, DURATION_S,
                     params={'side_m': SIDE_M}, score={'task': 'square', 'side_m': SIDE_M},
                     extra={'square_path': [list(p) for p in path]},
                     comment='A %g m square (left turns) from a random start, %s.' % (
                         SIDE_M, family.replace('_', ' ')))
    return redraw(draw, 'square scene')


FAMILIES = {
    'open': lambda rng, i: _scene(rng, i, 'open'),
    'near_wall': lambda rng, i: _scene(rng, i, 'near_wall'),
    'clutter': lambda rng, i: _scene(rng, i, 'clutter'),
}
