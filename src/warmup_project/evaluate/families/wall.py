"""Wall scenes: random rooms to follow the wall of, at a random distance.

A room is a star-shaped polygon of 6 to 12 vertices (so inside and outside corners at
any angle, long and short walls), sometimes with a gap narrower than the robot in one
wall, and sometimes a round obstacle near a wall (the robot may or may not fit between
them). The robot starts at the distance from the middle of the longest wall, along it.
Feasible: every interior angle lies in ANGLE_RANGE_DEG, every wall is at least MIN_EDGE_M
long, and along every wall, the track at the distance is nowhere nearer than the
distance plus the body (plus TRACK_MARGIN_M) to a wall that is not its neighbour.
"""
import math

from warmup_project.evaluate.families.common import (
    ROBOT_R, clearance, obstacle_dicts, redraw, robot_pose)
from warmup_project.evaluate.scene import Scene
from warmup_project.geometry import point_segment_distance

VERTICES = (6, 12)
RADIUS_M = (1.8, 4.0)
MIN_EDGE_M = 0.5
ANGLE_RANGE_DEG = (60.0, 300.0)
DISTANCE_M = (0.3, 1.0)
TRACK_MARGIN_M = 0.1
TRACK_STEP_M = 0.1
GAP_CHANCE = 0.4
GAP_M = (0.08, 0.25)            # narrower than the robot: it must not drive into it
GAP_MIN_EDGE_M = 1.5
OBSTACLE_CHANCE = 0.5
OBSTACLE_R_M = (0.05, 0.15)
OBSTACLE_GAP_M = (0.05, 0.6)    # surface to wall
DURATION_S = 60.0


def _vertices(rng):
    n = rng.randint(*VERTICES)
    angles = sorted(rng.uniform(0.0, 2.0 * math.pi) for _ in range(n))
    out = []
    for a in angles:
        r = rng.uniform(*RADIUS_M)
        out.append((r * math.cos(a), r * math.sin(a)))
    return out


def _interior_angles_deg(v):
    """Interior angle at each vertex of a counter-clockwise polygon."""
    n = len(v)
    out = []
    for i in range(n):
        a, b, c = v[i - 1], v[i], v[(i + 1) % n]
        h_in = math.atan2(b[1] - a[1], b[0] - a[0])
        h_out = math.atan2(c[1] - b[1], c[0] - b[0])
        turn = math.atan2(math.sin(h_out - h_in), math.cos(h_out - h_in))   # + = left
        out.append(180.0 - math.degrees(turn))
    return out


def _track_ok(v, distance_m):
    n = len(v)
    edges = [(v[i][0], v[i][1], v[(i + 1) % n][0], v[(i + 1) % n][1]) for i in range(n)]
    need = distance_m + ROBOT_R + TRACK_MARGIN_M
    for i, (x1, y1, x2, y2) in enumerate(edges):
        length = math.hypot(x2 - x1, y2 - y1)
        ux, uy = (x2 - x1) / length, (y2 - y1) / length
        nx, ny = -uy, ux                                   # inward for counter-clockwise
        others = [e for k, e in enumerate(edges) if k not in (i, (i - 1) % n, (i + 1) % n)]
        steps = max(1, int(length / TRACK_STEP_M))
        for k in range(steps + 1):
            t = k / float(steps)
            p = (x1 + t * (x2 - x1) + distance_m * nx, y1 + t * (y2 - y1) + distance_m * ny)
            if any(point_segment_distance(p, e) < need for e in others):
                return False
    return True


def _room(rng, index):
    def draw():
        v = _vertices(rng)
        n = len(v)
        lengths = [math.hypot(v[(i + 1) % n][0] - v[i][0], v[(i + 1) % n][1] - v[i][1])
                   for i in range(n)]
        if min(lengths) < MIN_EDGE_M:
            return None
        if not all(ANGLE_RANGE_DEG[0] <= a <= ANGLE_RANGE_DEG[1] for a in _interior_angles_deg(v)):
            return None
        distance_m = rng.uniform(*DISTANCE_M)
        if not _track_ok(v, distance_m):
            return None
        start_edge = max(range(n), key=lambda i: lengths[i])
        features = []
        # walls: one closed polyline, or two open ones around a gap in a long wall
        ring = v + [v[0]]
        walls = [[list(p) for p in ring]]
        gap_edge = None
        long_edges = [i for i in range(n) if lengths[i] >= GAP_MIN_EDGE_M and i != start_edge]
        if long_edges and rng.random() < GAP_CHANCE:
            gap_edge = rng.choice(long_edges)
            width = rng.uniform(*GAP_M)
            a, b = v[gap_edge], v[(gap_edge + 1) % n]
            t0 = rng.uniform(0.3, 0.7) - 0.5 * width / lengths[gap_edge]
            t1 = t0 + width / lengths[gap_edge]
            pa = (a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1]))
            pb = (a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1]))
            # the ring opened at the gap: from pb round to pa
            order = [pb] + [v[(gap_edge + 1 + k) % n] for k in range(n)] + [pa]
            walls = [[list(p) for p in order]]
            features.append('a %.2f m gap' % width)
        obstacles = []
        if rng.random() < OBSTACLE_CHANCE:
            edge = rng.choice([i for i in range(n) if i not in (start_edge, gap_edge)])
            a, b = v[edge], v[(edge + 1) % n]
            r = rng.uniform(*OBSTACLE_R_M)
            gap = rng.uniform(*OBSTACLE_GAP_M)
            t = rng.uniform(0.3, 0.7)
            ux, uy = (b[0] - a[0]) / lengths[edge], (b[1] - a[1]) / lengths[edge]
            obstacles.append((a[0] + t * (b[0] - a[0]) - uy * (gap + r),
                              a[1] + t * (b[1] - a[1]) + ux * (gap + r), r))
            features.append('an obstacle %.2f m off a wall (%s)' % (
                gap, 'the robot fits between' if gap > 2.0 * ROBOT_R else 'too narrow to pass'))
        # the start: the middle of the longest wall, at the distance, along it; either way round
        a, b = v[start_edge], v[(start_edge + 1) % n]
        ux, uy = (b[0] - a[0]) / lengths[start_edge], (b[1] - a[1]) / lengths[start_edge]
        x = 0.5 * (a[0] + b[0]) - uy * distance_m
        y = 0.5 * (a[1] + b[1]) + ux * distance_m
        yaw = math.atan2(uy, ux) if rng.random() < 0.5 else math.atan2(-uy, -ux)
        edges = [(v[i][0], v[i][1], v[(i + 1) % n][0], v[(i + 1) % n][1]) for i in range(n)]
        if clearance((x, y), edges, obstacles) < ROBOT_R + TRACK_MARGIN_M:
            return None
        world = {'robot': robot_pose(x, y, yaw), 'walls': walls}
        if obstacles:
            world['obstacles'] = obstacle_dicts(obstacles)
        return Scene('wall_rooms_%03d' % index, 'wall', 'rooms', world, DURATION_S,
                     params={'distance_m': distance_m},
                     score={'task': 'wall', 'distance_m': distance_m},
                     comment='A %d-wall room followed at %.2f m%s.' % (
                         n, distance_m, ', with ' + ' and '.join(features) if features else ''))
    return redraw(draw, 'wall room')


FAMILIES = {'rooms': _room}
