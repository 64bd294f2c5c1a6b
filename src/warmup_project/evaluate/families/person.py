"""Person scenes: a person walking a random path in a room, the robot starting behind them.

Families:
  walk       0.1 to 0.28 m/s (the robot's top speed is 0.3), sharp turns (walking back
             toward the robot), pauses
  close      the person first stands 0.3 to 0.6 m in front of the robot (a few returns
             per leg), then walks
  furniture  a walk that passes close to table legs, chair legs and boxes
  fast       0.3 to 0.5 m/s, pausing at every waypoint: scored on keeping the track and
             closing the gap at each pause, not on the band
  distractor a walk as in walk, and a second walker (0.2 to 0.45 m/s, after a wait of 0 to
             8 s) who crosses the line from the robot's start through the person's first
             place, between the two or up to 1.5 m beyond the person, then walks on about
             the room: the follower must never take them for the person. The two never
             meet: rehearsed without the robot (the simulator's own walkers, at
             REHEARSAL_TICK_S), their centres stay MEET_M apart, as people passing each
             other do. The rehearsal only picks the scenes: the person walks their path
             in it, as they always did. With the robot in the room the timing is not the
             rehearsal's, and in the simulator the passer-by waits for the person and the
             person walks round a passer-by in their way (sim.person: PASS_M): two people
             in one place would be one cluster no tracker can part
Every waypoint and every leg of the walk keeps WALL_MARGIN_M from the walls and
PATH_CLEAR_M from furniture, so the person can walk it and the robot can follow.
Every person scene runs with the laser's persistent dropouts (SIM: missing beams that stay
on the same stretches of wall and furniture scan after scan, as on the real robot; the
default per_scan model redraws them every scan).
"""
import math

from warmup_project.evaluate.families.common import (
    ROBOT_R, box, clearance, obstacle_dicts, path_clearance, redraw, robot_pose, segments_of)
from warmup_project.evaluate.scene import Scene
from warmup_project.sim.core import OTHER_KEEP_M
from warmup_project.sim.person import Person
from warmup_project.world import world_from_dict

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
SIM = {'dropouts': 'surface'}  # neato_sim's params for every person scene (see above)
OTHER_SPEED_MPS = (0.2, 0.45)
OTHER_WAIT_S = (0.0, 8.0)
OTHER_CROSS_AT = (0.4, 2.5)    # where it crosses, in robot-to-person distances from the robot
OTHER_CROSS_M = (1.5, 2.5)     # it starts and ends this far either side of the line
OTHER_CROSS_DEG = 30.0         # crossing at 90 degrees to the line, give or take this
OTHER_ON_M = (1, 3)            # then as many more waypoints
MEET_M = 0.6                   # the person and the passer-by stay this far apart, centre to
                               # centre (shoulder to shoulder, passing in a corridor)
REHEARSAL_TICK_S = 0.05        # the rehearsal's step: 1.4 cm of a walk at 0.28 m/s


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
        if family == 'distractor':
            other = _crossing(rng, (x, y), first, inside)
            if other is None:
                return None
            world['others'] = [other]
            if _closest_m(world) < MEET_M:
                return None
        return world, speed

    return redraw(draw, 'person walk')


def _crossing(rng, robot_xy, person_xy, inside):
    """Another walker's walk across the robot-to-person line (see the module docstring), or
    None when it leaves the room or starts within a metre of the robot."""
    rx, ry = robot_xy
    dx, dy = person_xy[0] - rx, person_xy[1] - ry
    at = rng.uniform(*OTHER_CROSS_AT)
    cx, cy = rx + at * dx, ry + at * dy
    across = math.atan2(dy, dx) + math.pi / 2.0 + math.radians(
        rng.uniform(-OTHER_CROSS_DEG, OTHER_CROSS_DEG))
    side = 1.0 if rng.random() < 0.5 else -1.0
    half = rng.uniform(*OTHER_CROSS_M)
    start = (cx - side * half * math.cos(across), cy - side * half * math.sin(across))
    end = (cx + side * half * math.cos(across), cy + side * half * math.sin(across))
    path = [[start[0], start[1], rng.uniform(*OTHER_WAIT_S)], [end[0], end[1]]]
    heading = math.atan2(end[1] - start[1], end[0] - start[0])
    for _ in range(rng.randint(*OTHER_ON_M)):
        heading += math.radians(rng.uniform(-TURN_DEG, TURN_DEG))
        leg = rng.uniform(*LEG_M)
        path.append([path[-1][0] + leg * math.cos(heading), path[-1][1] + leg * math.sin(heading)])
    if not all(inside(p) for p in path) or math.hypot(start[0] - rx, start[1] - ry) < 1.0:
        return None
    return {'path': path, 'speed': rng.uniform(*OTHER_SPEED_MPS), 'loop': False}


def _closest_m(world):
    """How near (centre to centre, m) the person and the other walkers come in
    DURATION_S, walked as the simulator walks them, without the robot."""
    w = world_from_dict(world)
    person = Person(w.person)
    others = [Person(config, OTHER_KEEP_M) for config in w.others]
    away = (math.inf, math.inf)         # no robot in anyone's way
    closest = math.inf
    for _ in range(int(round(DURATION_S / REHEARSAL_TICK_S))):
        person.step(REHEARSAL_TICK_S, away, ROBOT_R)
        for other in others:
            other.step(REHEARSAL_TICK_S, away, ROBOT_R, [(person.x, person.y, person.reach_m)])
            closest = min(closest, math.hypot(other.x - person.x, other.y - person.y))
    return closest


def _scene(rng, index, family):
    world, speed = _walk(rng, family)
    score = {'task': 'person'}
    return Scene('person_%s_%03d' % (family, index), 'person', family, world, DURATION_S,
                 score=score, sim=SIM,
                 comment='A person walking at %.2f m/s (%s).' % (speed, family))


FAMILIES = {family: (lambda f: lambda rng, i: _scene(rng, i, f))(family)
            for family in ('walk', 'close', 'furniture', 'fast', 'distractor')}
