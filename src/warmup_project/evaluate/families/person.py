"""Person scenes: a person walking a random path in a room, the robot starting behind them.

Families:
  walk       0.1 to 0.28 m/s (the robot's top speed is 0.3), sharp turns (walking back
             toward the robot), pauses
  close      the person first stands 0.3 to 0.6 m in front of the robot (a few returns
             per leg), then walks
  furniture  a walk that passes close to table legs, chair legs and boxes
  fast       0.3 to 0.5 m/s, pausing at every waypoint: scored on keeping the track and
             closing the gap at each pause, not on the band
Every waypoint and every leg of the walk keeps WALL_MARGIN_M from the walls and
PATH_CLEAR_M from furniture, so the person can walk it and the robot can follow.
"""
import math

from warmup_project.evaluate.families.common import (
    ROBOT_R, box, clearance, obstacle_dicts, path_clearance, redraw, robot_pose, segments_of)
from warmup_project.evaluate.scene import Scene

ROOM_M = 8.0
WALL_MARGIN_M = 0.8
START_AHEAD_M = 1.0         # the person's first place, ahead of the robot
START_WAIT_S = 3.0          # and how long they wait there (time to be found)
CLOSE_AHEAD_M = (0.4, 0.7)  # close: centre to centre (legs 0.3 to 0.6 m from the laser)
CLOSE_WAIT_S = (5.0, 10.0)
WAYPOINTS = (3, 6)
LEG_M = (1.2, 3.0)
TURN_DEG = 150.0            # a new leg turns up to this much either way
PAUSE_CHANCE = 0.4
PAUSE_S = (2.0, 6.0)
SPEED_MPS = (0.1, 0.28)
FAST_SPEED_MPS = (0.3, 0.5)
FAST_PAUSE_S = (5.0, 8.0)
FURNITURE = (4, 8)
FURNITURE_R_M = (0.02, 0.25)   # a chair leg to a box
FURNITURE_OFF_PATH_M = (0.3, 0.8)
PATH_CLEAR_M = 0.3             # the person's legs and the robot pass furniture by this
DURATION_S = 60.0


def _walk(rng, family):
    half = ROOM_M / 2.0
    walls = [box(-half, -half, half, half)]
    segs = segments_of(walls)
    inner = half - WALL_MARGIN_M

    def inside(p):
        return abs(p[0]) <= inner and abs(p[1]) <= inner

    def draw():
        x, y = rng.uniform(-inner, inner), rng.uniform(-inner, inner)
        yaw = rng.uniform(-math.pi, math.pi)
        if family == 'close':
            ahead, wait = rng.uniform(*CLOSE_AHEAD_M), rng.uniform(*CLOSE_WAIT_S)
        else:
            ahead, wait = START_AHEAD_M, START_WAIT_S
        first = (x + ahead * math.cos(yaw), y + ahead * math.sin(yaw))
        if not inside(first):
            return None
        path = [[first[0], first[1], wait]]
        heading = yaw
        fast = family == 'fast'
        for _ in range(rng.randint(*WAYPOINTS)):
            heading += math.radians(rng.uniform(-TURN_DEG, TURN_DEG))
            leg = rng.uniform(*LEG_M)
            p = (path[-1][0] + leg * math.cos(heading), path[-1][1] + leg * math.sin(heading))
            if not inside(p):
                return None
            pause = rng.uniform(*FAST_PAUSE_S) if fast else (
                rng.uniform(*PAUSE_S) if rng.random() < PAUSE_CHANCE else 0.0)
            path.append([p[0], p[1], pause] if pause > 0.0 else [p[0], p[1]])
        obstacles = []
        if family == 'furniture':
            pts = [(x, y)] + [(p[0], p[1]) for p in path]
            for _ in range(rng.randint(*FURNITURE)):
                for _ in range(50):
                    r = rng.uniform(*FURNITURE_R_M)
                    o = (rng.uniform(-half + r, half - r), rng.uniform(-half + r, half - r), r)
                    off = path_clearance(pts, [], [o])
                    if FURNITURE_OFF_PATH_M[0] + ROBOT_R <= off <= FURNITURE_OFF_PATH_M[1] + \
                            ROBOT_R and clearance((x, y), [], [o]) > ROBOT_R + PATH_CLEAR_M:
                        obstacles.append(o)
                        break
            if path_clearance(pts, segs, obstacles) < PATH_CLEAR_M:
                return None
        speed = rng.uniform(*(FAST_SPEED_MPS if fast else SPEED_MPS))
        world = {'robot': robot_pose(x, y, yaw), 'walls': walls,
                 'person': {'path': path, 'speed': speed, 'loop': False}}
        if obstacles:
            world['obstacles'] = obstacle_dicts(obstacles)
        return world, speed

    return redraw(draw, 'person walk')


def _scene(rng, index, family):
    world, speed = _walk(rng, family)
    score = {'task': 'person'}
    return Scene('person_%s_%03d' % (family, index), 'person', family, world, DURATION_S,
                 score=score,
                 comment='A person walking at %.2f m/s (%s).' % (speed, family))


FAMILIES = {family: (lambda f: lambda rng, i: _scene(rng, i, f))(family)
            for family in ('walk', 'close', 'furniture', 'fast')}
