"""How fast a behaviour that drives on odometry alone may go, given what the laser sees.

Pure Python, no rospy. Points in base_link (x forward, y left), metres, m/s.

DriveSquare plans on odometry and does not steer round anything; the state machine starts
it wherever the bump happened, often with the person or a wall beside or just ahead. The
laser, when it is there, only limits its forward speed:

  ahead   the nearest point the body sweeps, a disc of the body's radius plus
          sweep_margin_m driven straight ahead (`sweep_ahead_m`: a point beside the way is
          met later than one dead ahead at the same x, and one the disc passes by not at
          all): nearer than stop_ahead_m (from the centre, as for a point dead ahead) ->
          blocked, speed 0; beyond it the speed may rise from crawl_mps by slow_gain_per_s
          per metre, so the robot has slowed down well before it has to stop (and never
          stalls short of the stop, where a pause's timeout would not see it). Only what the
          disc would meet before the end of the side counts (the robot turns on the spot
          there), so the body may end a side sweep_margin_m from a point just past it. A
          strip of the disc's width in place of the disc stopped squares short of their end
          where a wall ran diagonally ahead that the body would have cleared; counting what
          the disc meets a little past the end stopped squares short of it too. The disc is
          driven straight; the heading hold's small curves are left to sweep_margin_m;
  beside  the nearest point anywhere in front of the robot's back (x >= -body_radius_m), of
          beside_xy if given (DriveSquare gives what is not background: furniture beside the
          way does not walk into the robot, and crawling past it timed squares out; the
          rest, within side_margin_m, keeps it under settled_beside_mps):
          within side_margin_m of the body the speed is at most crawl_mps (a person
          walking into the robot's side then meets a robot that is all but standing),
          rising to the full speed over side_ramp_m more. side_margin_m None: no such limit
          (PersonFollow, whose person is near it by design, limits ahead only).

`rear_clearance` is the free length behind the body: PersonFollow backs away from a person
who comes too close, and ObstacleAvoid's bump reflex backs off, only into free space.

Give it the points of a second or so of scans (perception.scan_memory.ScanMemory): the Neato
misses half of its beams or more, in runs, and one scan may not show the leg next to it.
"""
import math

import numpy as np

from warmup_project.geometry import clamp

DEFAULT_STOP_AHEAD_M = 0.32       # from the centre: 0.15 m in front of the bumper
DEFAULT_SWEEP_MARGIN_M = 0.03
DEFAULT_GRAZE_M = 0.01            # a point beside the body that driving on brings less than
                                  # this much nearer is not in the way (a person's leg against
                                  # the body's side, a little ahead of the wheels, held a square
                                  # from its first side: sweep_ahead_m)
DEFAULT_SLOW_GAIN_PER_S = 1.0     # m/s of speed allowed per m of room beyond stop_ahead_m
DEFAULT_SIDE_MARGIN_M = 0.10
DEFAULT_SIDE_RAMP_M = 0.30
DEFAULT_CRAWL_MPS = 0.05
SETTLED_BESIDE_MPS = 0.15         # with beside_xy: past background within the side margin
BACKOFF_REAR_MARGIN_M = 0.1       # a bump reflex backs off only with this much free behind


class ClearanceLimit(object):
    """compute(points_xy, max_linear_mps, remaining_m=inf, beside_xy=None) -> (speed limit in
    m/s, blocked); beside_xy: the points the beside limit judges (default: points_xy).

    remaining_m: how far the centre still drives straight ahead (to the end of a square's
    side). What lies beyond that, plus the body and the sweep margin, is not in the way:
    the robot turns before it gets there."""

    def __init__(self, body_radius_m, stop_ahead_m=DEFAULT_STOP_AHEAD_M,
                 sweep_margin_m=DEFAULT_SWEEP_MARGIN_M, slow_gain_per_s=DEFAULT_SLOW_GAIN_PER_S,
                 side_margin_m=DEFAULT_SIDE_MARGIN_M, side_ramp_m=DEFAULT_SIDE_RAMP_M,
                 crawl_mps=DEFAULT_CRAWL_MPS, settled_beside_mps=SETTLED_BESIDE_MPS,
                 graze_m=DEFAULT_GRAZE_M):
        if side_ramp_m <= 0.0:
            raise ValueError('side_ramp_m must be > 0, got %r' % side_ramp_m)
        self.body_radius_m = body_radius_m
        self.stop_ahead_m = stop_ahead_m
        self.half_width_m = body_radius_m + sweep_margin_m
        self.slow_gain_per_s = slow_gain_per_s
        self.side_margin_m = side_margin_m
        self.side_ramp_m = side_ramp_m
        self.crawl_mps = crawl_mps
        self.settled_beside_mps = settled_beside_mps
        self.graze_m = graze_m

    def _gap_m(self, xy):
        """The gap from the body to the nearest of xy in front of its back (inf: none)."""
        front = xy[xy[:, 0] >= -self.body_radius_m]
        if not len(front):
            return math.inf
        return float(np.min(np.hypot(front[:, 0], front[:, 1]))) - self.body_radius_m

    def compute(self, points_xy, max_linear_mps, remaining_m=math.inf, beside_xy=None):
        xy = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        ahead = sweep_ahead_m(xy, self.half_width_m, self.graze_m, self.body_radius_m)
        if ahead - self.half_width_m > max(0.0, remaining_m):
            ahead = math.inf        # met only past the end of the run: the robot turns first
        if ahead < self.stop_ahead_m:
            return 0.0, True
        crawl = min(self.crawl_mps, max_linear_mps)
        limit = max_linear_mps
        if math.isfinite(ahead):
            limit = min(limit, crawl + self.slow_gain_per_s * (ahead - self.stop_ahead_m))
        if beside_xy is not None:
            if self.side_margin_m is not None and \
                    self._gap_m(xy) <= self.side_margin_m:
                limit = min(limit, max(self.settled_beside_mps, crawl))
            xy = np.asarray(beside_xy, dtype=float).reshape(-1, 2)
            xy = xy[np.all(np.isfinite(xy), axis=1)]
        gap = self._gap_m(xy)
        if math.isfinite(gap) and self.side_margin_m is not None:
            share = clamp((gap - self.side_margin_m) / self.side_ramp_m, 0.0, 1.0)
            limit = min(limit, crawl + (max_linear_mps - crawl) * share)
        return max(0.0, limit), False


def sweep_ahead_m(xy, radius_m, graze_m=0.0, body_radius_m=None):
    """How far ahead a disc of radius_m, driven straight along +x from the origin, meets the
    nearest of the points xy (base_link), told as the x at which a point dead ahead would be
    met: x - sqrt(radius^2 - y^2) + radius for a point with |y| <= radius_m, i.e. the
    centre's travel to the touch plus radius_m (below radius_m: the point is inside the disc
    already). Points at x <= 0 and non-finite ones are not met; inf when none is. Nor is a
    point beside the body (|y| >= body_radius_m, default radius_m: the body does not touch
    it driving on) that driving on brings less than graze_m nearer to the centre than it is
    now (hypot(x, y) - |y| < graze_m): the body passes it, within radius_m's margin only."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    ahead = xy[(xy[:, 0] > 0.0) & (np.abs(xy[:, 1]) <= radius_m)]
    if graze_m > 0.0:
        side = np.abs(ahead[:, 1])
        body = radius_m if body_radius_m is None else body_radius_m
        ahead = ahead[(np.hypot(ahead[:, 0], ahead[:, 1]) - side >= graze_m) | (side < body)]
    if not len(ahead):
        return math.inf
    return float(np.min(ahead[:, 0] - np.sqrt(radius_m ** 2 - ahead[:, 1] ** 2))) + radius_m


def rear_clearance(xy, body_radius_m, half_width_m=None):
    """Free space behind the body: the distance from the robot's back (x = -body_radius_m) to
    the nearest point in the corridor behind it (|y| <= half_width_m, default the body's
    radius), or inf when that corridor holds no point. xy: (N, 2) points in base_link."""
    half = body_radius_m if half_width_m is None else half_width_m
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    behind = xy[(xy[:, 0] < 0.0) & (np.abs(xy[:, 1]) <= half)]
    if len(behind) == 0:
        return float('inf')
    return max(0.0, float(np.min(-behind[:, 0])) - body_radius_m)
