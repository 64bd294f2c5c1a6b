"""What the scene generators share: rooms, geometry checks, a bounded redraw loop."""
import math

from warmup_project.geometry import point_segment_distance
from warmup_project.neato import ROBOT_RADIUS_M

MAX_TRIES = 2000            # draws of one scene before a generator gives up (a bug, not bad luck)


class GenerationError(RuntimeError):
    """A generator found no scene satisfying its rules in MAX_TRIES draws."""


def redraw(draw, what):
    """Call draw() until it returns something other than None."""
    for _ in range(MAX_TRIES):
        scene = draw()
        if scene is not None:
            return scene
    raise GenerationError('no %s satisfies its rules in %d draws' % (what, MAX_TRIES))


def box(x0, y0, x1, y1):
    """A closed rectangular wall polyline."""
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]


def segments_of(walls):
    return [(a[0], a[1], b[0], b[1]) for line in walls for a, b in zip(line[:-1], line[1:])]


def segment_segment_distance(a, b):
    """Distance between two segments (x1, y1, x2, y2) (0 when they cross)."""
    if _cross(a, b):
        return 0.0
    return min(point_segment_distance(a[:2], b), point_segment_distance(a[2:], b),
               point_segment_distance(b[:2], a), point_segment_distance(b[2:], a))


def _cross(a, b):
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    p1, p2, q1, q2 = a[:2], a[2:], b[:2], b[2:]
    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return d1 * d2 < 0.0 and d3 * d4 < 0.0


def clearance(p, segments, obstacles):
    """Distance from a point to the nearest wall segment or obstacle surface."""
    best = math.inf
    for s in segments:
        best = min(best, point_segment_distance(p, s))
    for ox, oy, r in obstacles:
        best = min(best, math.hypot(p[0] - ox, p[1] - oy) - r)
    return best


def path_clearance(points, segments, obstacles, step_m=0.05):
    """The smallest clearance along a polyline of points."""
    best = math.inf
    for a, b in zip(points[:-1], points[1:]):
        n = max(1, int(math.hypot(b[0] - a[0], b[1] - a[1]) / step_m))
        for k in range(n + 1):
            t = k / float(n)
            best = min(best, clearance((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])),
                                       segments, obstacles))
    return best


def obstacle_dicts(obstacles):
    return [{'x': x, 'y': y, 'r': r} for x, y, r in obstacles]


def robot_pose(x, y, yaw):
    return {'x': x, 'y': y, 'yaw': math.atan2(math.sin(yaw), math.cos(yaw))}


ROBOT_R = ROBOT_RADIUS_M
