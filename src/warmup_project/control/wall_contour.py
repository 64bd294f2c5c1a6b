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
              (by at most max_dist_error_m: a far wall is approached at a bounded angle);
              fP is chosen as f0 is, by the side rule, going the tangent's way. Where f0
              is no foot on a line (round a post or a wall's end), the tangent leaves the
              level set: there the carrot goes in MARCH_STEPS steps, each moved onto the
              level set and the next along its tangent there
  kappa = 2 y_C / |C|^2 (the arc through C), w = linear_mps kappa,
  v = linear_mps clamp(min(1 - |bearing of C| / slow_angle_rad,
                           max(|C| / lookahead, CORNER_SPEED_FRACTION)), min_speed_fraction, 1)
      (the carrot nearer than the lookahead: a corner of the level set, an inside corner,
      ahead; or, a little, the level set bending round a post); a carrot more than SPIN_RAD
      off the heading: turn on the spot at max_turn_radps first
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
                                        # (further round is the far side: see surface_foot)
WALL_ACROSS_RAD = math.radians(75.0)    # a wall whose foot lies further round the far side
                                        # is across, all its stretch (less, it may be the
                                        # second wall of an inside corner as sharp as 15 deg)
CHANNEL_M = 0.05                 # a return on the side followed this near the nearest wins
                                 # over a nearer one more than TIE_FAR_SIDE_RAD round the
                                 # other side: in a channel (between an obstacle and a wall,
                                 # both about as near) or a pocket, taking the surface across
                                 # turns the robot to and fro, or round and round, for good
CORNER_SPEED_FRACTION = 0.5      # nearing an inside corner, no slower than this share of
                                 # linear_mps (slower would creep the last centimetres)
PROJECTIONS = 4                  # projections of the carrot onto the level set, at most
PROJECTED_M = 0.005              # ...stopping once it moves less than this
MARCH_STEPS = 3                  # round a post or a wall's end the carrot goes in this many steps
LOOKAHEAD_SHARE = 0.9            # P at most this share of the way to the nearest surface
FOOT_ON_STRETCH_M = 0.02         # the perpendicular foot may lie this far past the fitted stretch
WALL_INLIER_M = 0.04             # a return this near a fitted wall's line lies on that wall

Contour = collections.namedtuple('Contour', 'v w foot_xy distance_m angle_rad carrot_xy on_line')


def _nearest(pts, p):
    d2 = (pts[:, 0] - p[0]) ** 2 + (pts[:, 1] - p[1]) ** 2
    i = int(np.argmin(d2))
    return pts[i], math.sqrt(float(d2[i]))


def surface_foot(pts, p, fit_radius_m=DEFAULT_FIT_RADIUS_M, fit_rms_m=DEFAULT_FIT_RMS_M,
                 min_fit_points=DEFAULT_MIN_FIT_POINTS, side_sign=None, tie_m=0.0,
                 heading_rad=0.0):
    """The nearest point of the surface (returns pts, (N, 2)) to point p: (foot (2,), on_line).

    The nearest return, or, where the returns within fit_radius_m of it lie on a line and
    p's perpendicular foot on it falls within them, that foot.

    Given side_sign, p goes heading_rad with the surface on that side, and the surface on
    the other side is the nearest only when it is more than CHANNEL_M nearer than the
    nearest return on the side followed (in a channel or a pocket, taking the surface
    across turns the robot to and fro, or round and round, for good). The other side is
    what lies more than TIE_FAR_SIDE_RAD round from heading_rad, and the stretch of the
    nearest wall there when p's own foot on it lies more than WALL_ACROSS_RAD round: that
    wall also reaches round ahead (_wall_across). With tie_m 0, a nearest return not
    TIE_FAR_SIDE_RAD round is taken at once, unlooked at. Given tie_m too, of the returns
    within tie_m of the nearest distance, the one farthest round ahead: at an inside corner
    the wall ahead wins as soon as it is as near as the wall beside, and the foot does not
    flip back while the robot turns."""
    fit = (fit_radius_m, fit_rms_m, min_fit_points)
    q, r = _nearest(pts, p)
    if side_sign is not None and (tie_m > 0.0 or _far_round(q, p, side_sign, heading_rad)):
        rel = pts - np.asarray(p, dtype=float)
        bearing = wrap_angle(np.arctan2(rel[:, 1], rel[:, 0]) - heading_rad)
        dist = np.hypot(rel[:, 0], rel[:, 1])
        far_side = -side_sign * bearing > TIE_FAR_SIDE_RAD
        near_side = ~far_side & ~_wall_across(pts, p, dist, far_side, side_sign, heading_rad,
                                              fit)
        if np.any(near_side):
            i = int(np.argmin(np.where(near_side, dist, np.inf)))
            if dist[i] <= r + CHANNEL_M:
                q, r = pts[i], float(dist[i])
        tied = (dist <= r + tie_m) & near_side
        if tie_m > 0.0 and np.any(tied):
            phi = wrap_angle(bearing[tied] - side_sign * math.pi / 2.0)
            ahead = pts[tied][int(np.argmin(side_sign * phi))]
            # only another surface: along one wall the tied returns lie within 25 degrees
            # of the nearest (acos(r / (r + tie_m)) at r >= 0.3 m), and the line fit finds
            # the foot
            turn = angle_diff(math.atan2(ahead[1] - p[1], ahead[0] - p[0]),
                              math.atan2(q[1] - p[1], q[0] - p[0]))
            if abs(turn) > TIE_MIN_TURN_RAD:
                q = ahead
    line = _line_near(pts, q, *fit)
    if line is None:
        return q, False
    foot = _perpendicular_foot(line, p)
    return (foot, True) if foot is not None else (q, False)


def _far_round(q, p, side_sign, heading_rad, limit_rad=TIE_FAR_SIDE_RAD):
    """True where q lies more than limit_rad round the far side, seen from p going
    heading_rad with the surface on side side_sign."""
    bearing = angle_diff(math.atan2(q[1] - p[1], q[0] - p[0]), heading_rad)
    return -side_sign * bearing > limit_rad


def _wall_across(pts, p, dist, far_side, side_sign, heading_rad, fit):
    """Mask of the returns on the nearest wall on the far side (on its fitted line, within
    fit_radius_m of its fitted stretch), when p's perpendicular foot falls on that stretch
    and more than WALL_ACROSS_RAD round the far side: the wall lies across, and its stretch
    ahead is no surface on the side followed (in a pocket, taking it turned the robot round
    for good: wall_rooms_010, seed 113)."""
    across = np.zeros(len(pts), dtype=bool)
    if not np.any(far_side):
        return across
    line = _line_near(pts, pts[int(np.argmin(np.where(far_side, dist, np.inf)))], *fit)
    if line is None:
        return across
    foot = _perpendicular_foot(line, p)
    if foot is None:
        return across
    if not _far_round(foot, p, side_sign, heading_rad, WALL_ACROSS_RAD):
        return across
    centre, direction, along = line
    rel = pts - centre
    off = rel.dot(np.array([-direction[1], direction[0]]))
    at = rel.dot(direction)
    return (np.abs(off) <= WALL_INLIER_M) & (at >= along.min() - fit[0]) & \
        (at <= along.max() + fit[0])


def _line_near(pts, q, fit_radius_m, fit_rms_m, min_fit_points):
    """(centre, direction, along (the returns' positions on it)) of the line the returns
    within fit_radius_m of q lie on, or None where they are too few or not on a line."""
    near = pts[(pts[:, 0] - q[0]) ** 2 + (pts[:, 1] - q[1]) ** 2 <= fit_radius_m ** 2]
    if len(near) < min_fit_points:
        return None
    centre, direction, rms = fit_line(near)
    if rms > fit_rms_m:
        return None
    return centre, direction, (near - centre).dot(direction)


def _perpendicular_foot(line, p):
    """p's perpendicular foot on line (from _line_near), or None where it falls off the
    stretch of returns."""
    centre, direction, along = line
    t = float(np.dot(np.asarray(p, dtype=float) - centre, direction))
    if t < along.min() - FOOT_ON_STRETCH_M or t > along.max() + FOOT_ON_STRETCH_M:
        return None
    return centre + t * direction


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
        # round a post or a wall's end the tangent leaves the level set: one step of reach
        # along it can come nearer another surface close by (a channel narrower than the
        # step's departure, reach^2 / 2 r) and put the carrot on that surface's level set,
        # the wrong way round it (wall_rooms_010, seed 113); in short steps it stays on
        # the surface followed
        steps = 1 if on_line else MARCH_STEPS
        carrot, target = np.zeros(2), None
        for _ in range(steps):
            carrot = carrot + (reach / steps) * np.array([math.cos(tangent), math.sin(tangent)])
            got = self._onto_level_set(pts, carrot, tangent, target)
            if got is None:
                return Contour(0.0, 0.0, tuple(foot), r0, 0.0, (0.0, 0.0), on_line)
            carrot, target, foot_p = got
            to_foot = math.atan2(foot_p[1] - carrot[1], foot_p[0] - carrot[0])
            tangent = to_foot - s * math.pi / 2.0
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

    def _onto_level_set(self, pts, point, heading_rad, target=None):
        """(point moved onto the level set, the distance it keeps, its foot), or None where
        point lies on a return. heading_rad: the way the level set goes there, with the
        surface on the side followed (surface_foot's side rule); target: the distance;
        None: distance_m, but no more than max_dist_error_m nearer or farther than point
        is (a far wall is approached at a bounded angle)."""
        # once on a straight wall; again in a corner, where moving off one wall can bring
        # the point near the other
        for _ in range(PROJECTIONS):
            foot_p, _ = surface_foot(pts, point, side_sign=self.side_sign,
                                     heading_rad=heading_rad, **self.fit)
            away = point - foot_p
            dist_p = float(math.hypot(away[0], away[1]))
            if dist_p < 1e-6:
                return None
            if target is None:
                target = clamp(self.distance_m, dist_p - self.max_dist_error_m,
                               dist_p + self.max_dist_error_m)
            point = foot_p + away * (target / dist_p)
            if abs(dist_p - target) < PROJECTED_M:
                break
        return point, target, foot_p
