"""Wall following as contour following: keep the nearest surface on one side at distance_m.

Pure Python and numpy, no rospy. Frame: base_link (x forward, y left); metres, radians.

The returns around the robot are the surface. Its distance field r(p) (how far point p is
from the nearest return) has a level set r = distance_m: the track that keeps distance_m
from every wall and obstacle. Following it with the surface on side s (+1 left, -1 right)
goes round inside and outside corners of any angle, and round an obstacle near a wall when
the robot cannot pass between them, with no corner states at all. It is what the scorer
judges: the distance to the nearest surface.

One step (ContourFollower.compute), pure pursuit of a point on that level set:
  foot f0     the nearest return to the robot (or, of those within TIE_M of its distance
              and on another surface, the one farthest round ahead: see surface_foot);
              where the returns near it lie on a line (total least squares, rms <=
              fit_rms_m) and the robot's perpendicular foot falls on that stretch, the
              foot of the perpendicular instead (range noise moves the nearest return
              along a wall by about sqrt(2 distance noise))
  tangent     the direction along the level set with the surface on side s: f0's bearing
              minus s pi/2
  P           lookahead_m along the tangent (at most LOOKAHEAD_SHARE of the distance to f0,
              so P lies in free space)
  carrot C    P moved along the line from its own foot fP to distance_m from the surface
              (by at most max_dist_error_m: a far wall is approached at a bounded angle)
  kappa = 2 y_C / |C|^2 (the arc through C), w = linear_mps kappa,
  v = linear_mps clamp(min(1 - |bearing of C| / slow_angle_rad,
                           max(|C| / lookahead, CORNER_SPEED_FRACTION)), min_speed_fraction, 1)
      (the carrot nearer than the lookahead: a corner of the level set, an inside corner,
      ahead); a carrot more than SPIN_RAD off the heading: turn on the spot at
      max_turn_radps first
On a straight wall C lies lookahead_m ahead at distance_m. Before an inside corner fP is on
the wall ahead: C comes back to the corner of the level set, the robot slows to it and
turns on the spot there. Round an outside corner C lies on the circle of radius distance_m
about the corner, which pure pursuit holds exactly.
"""
import collections
import math

import numpy as np

from warmup_project.geometry import angle_diff, clamp, finite_points, fit_line, wrap_angle

DEFAULT_LOOKAHEAD_M = 0.3
DEFAULT_MEMORY_S = 1.0           # the returns of this long of scans (about five Neato scans):
                                 # with half a second, a run of missing beams beside the
                                 # robot leaves the nearest return well ahead or behind, and
                                 # the heading swings by up to 18 degrees
DEFAULT_FIT_RADIUS_M = 0.4
DEFAULT_FIT_RMS_M = 0.015
DEFAULT_MIN_FIT_POINTS = 5
DEFAULT_MAX_TURN_RADPS = 1.0
SPIN_RAD = math.radians(30.0)    # a carrot farther round than this: turn on the spot first
TIE_M = 0.03                     # returns this near the nearest distance tie (see surface_foot)
TIE_MIN_TURN_RAD = math.radians(30.0)   # ...if they lie this far round from the nearest
TIE_FAR_SIDE_RAD = math.radians(60.0)   # ...and no further round the other side than this
CHANNEL_M = 0.05                 # a return on the side followed this near the nearest wins
                                 # over a nearer one more than TIE_FAR_SIDE_RAD round the
                                 # other side: in a channel (between an obstacle and a wall,
                                 # both about as near) or a pocket, taking the surface across
                                 # turns the robot to and fro, or round and round, for good
CORNER_SPEED_FRACTION = 0.5      # nearing an inside corner, no slower than this share of
                                 # linear_mps (slower would creep the last centimetres)
PROJECTIONS = 4                  # projections of the carrot onto the level set, at most
PROJECTED_M = 0.005              # ...stopping once it moves less than this
LOOKAHEAD_SHARE = 0.9            # P at most this share of the way to the nearest surface
FOOT_ON_STRETCH_M = 0.02         # the perpendicular foot may lie this far past the fitted stretch

Contour = collections.namedtuple('Contour', 'v w foot_xy distance_m angle_rad carrot_xy on_line')


def _nearest(pts, p):
    d2 = (pts[:, 0] - p[0]) ** 2 + (pts[:, 1] - p[1]) ** 2
    i = int(np.argmin(d2))
    return pts[i], math.sqrt(float(d2[i]))


def surface_foot(pts, p, fit_radius_m=DEFAULT_FIT_RADIUS_M, fit_rms_m=DEFAULT_FIT_RMS_M,
                 min_fit_points=DEFAULT_MIN_FIT_POINTS, side_sign=None, tie_m=0.0):
    """The nearest point of the surface (returns pts, (N, 2)) to point p: (foot (2,), on_line).

    The nearest return, or, where the returns within fit_radius_m of it lie on a line and
    p's perpendicular foot on it falls within them, that foot. Given side_sign, of the
    returns within tie_m of the nearest distance, the one farthest round ahead of the
    robot following the surface on that side (p is the robot, at the origin): at an inside
    corner the wall ahead wins as soon as it is as near as the wall beside, and the foot
    does not flip back while the robot turns. A return more than TIE_FAR_SIDE_RAD round
    the other side (its bearing from the robot's heading) is not 'ahead', and is the
    nearest only when nothing on the side followed lies within CHANNEL_M of it."""
    q, r = _nearest(pts, p)
    if side_sign is not None and tie_m > 0.0:
        rel = pts - np.asarray(p, dtype=float)
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        dist = np.hypot(rel[:, 0], rel[:, 1])
        near_side = -side_sign * bearing <= TIE_FAR_SIDE_RAD
        if np.any(near_side):
            i = int(np.argmin(np.where(near_side, dist, np.inf)))
            if dist[i] <= r + CHANNEL_M:
                q, r = pts[i], float(dist[i])
        tied = (dist <= r + tie_m) & near_side
        if np.any(tied):
            phi = wrap_angle(bearing[tied] - side_sign * math.pi / 2.0)
            ahead = pts[tied][int(np.argmin(side_sign * phi))]
            # only another surface: along one wall the tied returns lie within 25 degrees
            # of the nearest (acos(r / (r + tie_m)) at r >= 0.3 m), and the line fit finds
            # the foot
            turn = angle_diff(math.atan2(ahead[1] - p[1], ahead[0] - p[0]),
                              math.atan2(q[1] - p[1], q[0] - p[0]))
            if abs(turn) > TIE_MIN_TURN_RAD:
                q = ahead
    near = pts[(pts[:, 0] - q[0]) ** 2 + (pts[:, 1] - q[1]) ** 2 <= fit_radius_m ** 2]
    if len(near) < min_fit_points:
        return q, False
    centre, direction, rms = fit_line(near)
    if rms > fit_rms_m:
        return q, False
    along = (near - centre).dot(direction)
    t = float(np.dot(np.asarray(p, dtype=float) - centre, direction))
    if t < along.min() - FOOT_ON_STRETCH_M or t > along.max() + FOOT_ON_STRETCH_M:
        return q, False
    return centre + t * direction, True


class ContourFollower(object):
    """compute(xy) -> Contour, or None when there is no return within max_range_m."""

    def __init__(self, side_sign, distance_m, linear_mps, max_dist_error_m, slow_angle_rad,
                 min_speed_fraction, max_range_m, lookahead_m=DEFAULT_LOOKAHEAD_M,
                 fit_radius_m=DEFAULT_FIT_RADIUS_M, fit_rms_m=DEFAULT_FIT_RMS_M,
                 max_turn_radps=DEFAULT_MAX_TURN_RADPS):
        if side_sign not in (1.0, -1.0, 1, -1):
            raise ValueError('side_sign must be +1 (left) or -1 (right), got %r' % side_sign)
        self.side_sign = float(side_sign)
        self.distance_m = distance_m
        self.linear_mps = linear_mps
        self.max_dist_error_m = max_dist_error_m
        self.slow_angle_rad = slow_angle_rad
        self.min_speed_fraction = min_speed_fraction
        self.max_range_m = max_range_m
        self.lookahead_m = lookahead_m
        self.fit = dict(fit_radius_m=fit_radius_m, fit_rms_m=fit_rms_m)
        self.max_turn_radps = max_turn_radps

    def compute(self, xy):
        pts = finite_points(xy)
        pts = pts[np.hypot(pts[:, 0], pts[:, 1]) <= self.max_range_m]
        if len(pts) == 0:
            return None
        s = self.side_sign
        foot, on_line = surface_foot(pts, np.zeros(2), side_sign=s, tie_m=TIE_M, **self.fit)
        r0 = float(math.hypot(foot[0], foot[1]))
        if r0 < 1e-6:
            return Contour(0.0, 0.0, tuple(foot), r0, 0.0, (0.0, 0.0), on_line)
        b0 = math.atan2(foot[1], foot[0])
        tangent = b0 - s * math.pi / 2.0
        reach = min(self.lookahead_m, LOOKAHEAD_SHARE * r0)
        ahead = reach * np.array([math.cos(tangent), math.sin(tangent)])
        carrot, target = ahead, None
        for _ in range(PROJECTIONS):        # onto the level set (once on a straight wall;
            foot_p, _ = surface_foot(pts, carrot, **self.fit)   # again in a corner, where
            away = carrot - foot_p                              # moving off one wall can
            dist_p = float(math.hypot(away[0], away[1]))        # bring it near the other)
            if dist_p < 1e-6:
                return Contour(0.0, 0.0, tuple(foot), r0, 0.0, (0.0, 0.0), on_line)
            if target is None:
                target = clamp(self.distance_m, dist_p - self.max_dist_error_m,
                               dist_p + self.max_dist_error_m)
            carrot = foot_p + away * (target / dist_p)
            if abs(dist_p - target) < PROJECTED_M:
                break
        bearing = math.atan2(carrot[1], carrot[0])
        if abs(bearing) > SPIN_RAD:
            v, w = 0.0, math.copysign(self.max_turn_radps, bearing)
        else:
            kappa = 2.0 * carrot[1] / max(float(carrot.dot(carrot)), 1e-9)
            # nearing a corner of the level set (an inside corner), the carrot comes nearer
            # than reach: slow down with it, so as to turn at the corner, not past it
            near = max(CORNER_SPEED_FRACTION, math.hypot(carrot[0], carrot[1]) / reach)
            v = self.linear_mps * clamp(min(1.0 - abs(bearing) / self.slow_angle_rad, near),
                                        self.min_speed_fraction, 1.0)
            w = self.linear_mps * kappa
        return Contour(v, w, (float(foot[0]), float(foot[1])), r0,
                       angle_diff(b0, s * math.pi / 2.0),
                       (float(carrot[0]), float(carrot[1])), on_line)
