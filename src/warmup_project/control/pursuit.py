"""Pure pursuit: (v, w) that follow a path of odom points, and the point it pursues.

Pure Python and numpy, no rospy. A path is (N, 2) points in odom; the pose is (x, y, yaw) in
odom; metres, radians, m/s, rad/s.

    pursuit = PurePursuit(lookahead_m=0.4)
    linear_mps, angular_radps = pursuit.compute(path_xy, pose)
    pursuit.lookahead_xy      # the point pursued (odom), e.g. the potential field's attractor

The algorithm (Coulter's pure pursuit, as PythonRobotics writes it, with no state kept between
calls, so that a path replaced by the planner is followed at once):
  nearest    the point of the path (on its segments, not only its vertices) nearest the robot;
  lookahead  the point lookahead_m (default 0.4 m) further along the path, or its end;
  curvature  k = 2 * y / L^2, with (x, y) the lookahead point in base_link and L its distance:
             the arc through the robot, tangent to its heading, that meets the point;
  speed      max_linear_mps / (1 + curve_slow_m * |k|) (curve_slow_m default 0.5 m: half speed
             on a 0.5 m radius), and near the end at most max_linear_mps * remaining /
             slow_radius_m (remaining: the metres of path left; slow_radius_m default 0.5 m), but
             not below min_linear_mps (0.03 m/s), so that the robot does not stall short of it;
  turn       w = v * k; if |w| exceeds max_angular_radps (default neato.MAX_ANGULAR_RADPS), v
             is cut with it so that the robot still drives the arc; then the driver's wheel
             limit (neato.limit_twist, which keeps the ratio);
  behind     with the lookahead point more than turn_in_place_rad (default 60 degrees) off the
             heading an arc would swing the body wide: turn on the spot instead, at
             turn_gain_per_s (2.0) times the bearing, clamped;
  arrived    within goal_tolerance_m (0.05 m) of the path's end: stop, and `arrived` is True.
A non-finite pose or path point, or an empty path, gives (0.0, 0.0) and no lookahead point:
never a NaN out.
"""
import math

import numpy as np

from warmup_project import neato
from warmup_project.geometry import all_finite, clamp, to_local

LOOKAHEAD_M = 0.4
CURVE_SLOW_M = 0.5
SLOW_RADIUS_M = 0.5
MIN_LINEAR_MPS = 0.03
TURN_IN_PLACE_RAD = math.radians(60.0)
TURN_GAIN_PER_S = 2.0
GOAL_TOLERANCE_M = 0.05
EPS = 1e-9


def lookahead_point(path_xy, robot_xy, lookahead_m):
    """(point (2,), remaining_m): lookahead_m along the path past its point nearest robot_xy.

    remaining_m is the path's length from that nearest point to its end."""
    path = np.asarray(path_xy, dtype=float).reshape(-1, 2)
    if len(path) == 1:
        return path[0].copy(), 0.0
    robot = np.asarray(robot_xy[:2], dtype=float)
    start, seg = path[:-1], np.diff(path, axis=0)
    seg_len2 = np.einsum('ij,ij->i', seg, seg)
    with np.errstate(invalid='ignore', divide='ignore'):
        t = np.where(seg_len2 > 0.0, np.einsum('ij,ij->i', robot - start, seg) / seg_len2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    gap = np.hypot(*(start + t[:, np.newaxis] * seg - robot).T)
    k = int(np.argmin(gap))
    seg_len = np.sqrt(seg_len2)
    cum = np.concatenate(([0.0], np.cumsum(seg_len)))
    here = cum[k] + t[k] * seg_len[k]
    target = here + lookahead_m
    if target >= cum[-1]:
        return path[-1].copy(), float(cum[-1] - here)
    j = int(np.searchsorted(cum, target, side='right')) - 1
    return start[j] + (target - cum[j]) / seg_len[j] * seg[j], float(cum[-1] - here)


class PurePursuit(object):
    """compute(path_xy, pose) -> (linear_mps, angular_radps); see the module docstring.

    After each call: lookahead_xy (the (2,) odom point pursued, or None) and arrived."""

    def __init__(self, lookahead_m=LOOKAHEAD_M, max_linear_mps=neato.MAX_LINEAR_MPS,
                 max_angular_radps=neato.MAX_ANGULAR_RADPS, curve_slow_m=CURVE_SLOW_M,
                 slow_radius_m=SLOW_RADIUS_M, min_linear_mps=MIN_LINEAR_MPS,
                 turn_in_place_rad=TURN_IN_PLACE_RAD, turn_gain_per_s=TURN_GAIN_PER_S,
                 goal_tolerance_m=GOAL_TOLERANCE_M):
        if not (lookahead_m > 0.0 and slow_radius_m > 0.0):
            raise ValueError('lookahead_m and slow_radius_m must be > 0, got %r, %r'
                             % (lookahead_m, slow_radius_m))
        self.lookahead_m = lookahead_m
        self.max_linear_mps = max_linear_mps
        self.max_angular_radps = max_angular_radps
        self.curve_slow_m = curve_slow_m
        self.slow_radius_m = slow_radius_m
        self.min_linear_mps = min_linear_mps
        self.turn_in_place_rad = turn_in_place_rad
        self.turn_gain_per_s = turn_gain_per_s
        self.goal_tolerance_m = goal_tolerance_m
        self.lookahead_xy = None
        self.arrived = False

    def compute(self, path_xy, pose):
        self.lookahead_xy, self.arrived = None, False
        if path_xy is None or not all_finite(*pose[:3]):
            return 0.0, 0.0
        path = np.asarray(path_xy, dtype=float).reshape(-1, 2)
        if len(path) == 0 or not np.all(np.isfinite(path)):
            return 0.0, 0.0
        point, remaining_m = lookahead_point(path, pose, self.lookahead_m)
        self.lookahead_xy = point
        if math.hypot(path[-1][0] - pose[0], path[-1][1] - pose[1]) <= self.goal_tolerance_m:
            self.arrived = True
            return 0.0, 0.0
        x, y = to_local(pose, point)
        dist2 = x * x + y * y
        if dist2 < EPS:
            return 0.0, 0.0
        bearing = math.atan2(y, x)
        if abs(bearing) > self.turn_in_place_rad:
            return neato.limit_twist(0.0, clamp(self.turn_gain_per_s * bearing,
                                                -self.max_angular_radps, self.max_angular_radps))
        curvature = 2.0 * y / dist2
        linear = self.max_linear_mps / (1.0 + self.curve_slow_m * abs(curvature))
        near_end = self.max_linear_mps * remaining_m / self.slow_radius_m
        linear = min(linear, max(self.min_linear_mps, near_end))
        angular = linear * curvature
        if abs(angular) > self.max_angular_radps:
            linear *= self.max_angular_radps / abs(angular)
            angular = math.copysign(self.max_angular_radps, angular)
        return neato.limit_twist(linear, angular)
