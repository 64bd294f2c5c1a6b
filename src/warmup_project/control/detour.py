"""Detour: the heading nearest the person's bearing along which the body's way is free.

Pure numpy, no rospy. Points in base_link (x forward, y left), metres, radians.

A person walks past a chair or a table leg; the straight line from the robot to them runs
through it. Steering at the person's bearing, the robot's forward speed is held at zero by
what is ahead (control.clearance), and it waits there while the person walks on. Instead,
the person follower steers at the heading nearest the person's bearing whose way is free:

  reach    how far the way must be free: up to reach_m (REACH_M), and no further than the
           person less person_clear_m (their own legs are not in the way; the follower
           leaves the points near them out of its memory anyway);
  free     a heading is free when a disc of the body's radius plus margin_m, driven
           straight along it, meets no point before reach (clearance.sweep_ahead_m, told
           as the x at which a point dead ahead would be met; a point beside the body that
           driving on brings no nearer is passed, as the clearance limit passes it);
  choose   the person's bearing itself when it is free (nearly always: then nothing
           changes), else the nearest heading to it, in steps of step_rad up to
           max_offset_rad either way, that is free; of two as near, the side of the last
           detour (the robot does not swing from one side of a chair to the other); None
           when none is (the follower then steers at the person and waits, as before).

The heading goes to the person law in place of the bearing while the law drives forward
(backing off from a person too near, the robot faces them): the robot turns toward the free
way and drives round what is in the way, and back at the person once their way is free.
Headings are tried in whole steps: a max_offset_rad under step_rad tries none.

    detour = Detour(body_radius_m=0.165)
    heading_rad = detour.compute(points_xy, bearing_rad, range_m)   # None: no free way
"""
import math

import numpy as np

from warmup_project.control.clearance import (DEFAULT_GRAZE_M, DEFAULT_SWEEP_MARGIN_M,
                                              sweep_ahead_m)
from warmup_project.geometry import rotate_array, wrap_angle

REACH_M = 0.8                   # the way must be free this far at most (the robot re-plans
                                # every control step: further is the next steps' concern)
STEP_RAD = math.radians(10.0)   # the headings tried beside the bearing...
MAX_OFFSET_RAD = math.radians(90.0)   # ...up to this far off it, either way
PERSON_CLEAR_M = 0.3            # the way need not be free within this of the person


class Detour(object):
    def __init__(self, body_radius_m, reach_m=REACH_M, step_rad=STEP_RAD,
                 max_offset_rad=MAX_OFFSET_RAD, margin_m=DEFAULT_SWEEP_MARGIN_M,
                 person_clear_m=PERSON_CLEAR_M):
        if not (reach_m > 0.0 and step_rad > 0.0 and max_offset_rad >= 0.0):
            raise ValueError('reach_m and step_rad must be > 0 and max_offset_rad >= 0, got '
                             '%r, %r, %r' % (reach_m, step_rad, max_offset_rad))
        self.body_radius_m, self.radius_m = body_radius_m, body_radius_m + margin_m
        self.reach_m, self.person_clear_m = reach_m, person_clear_m
        steps = int(math.floor(max_offset_rad / step_rad + 1e-9))
        self.offsets = [k * step_rad for k in range(1, steps + 1)]
        self.reset()

    def reset(self):
        self.side = 1.0                 # the side of the last detour: +1 left, -1 right

    def free(self, points_xy, heading_rad, reach_m):
        """True when the body's way along heading_rad is free for reach_m."""
        return sweep_ahead_m(rotate_array(-heading_rad, points_xy), self.radius_m,
                             DEFAULT_GRAZE_M, self.body_radius_m) >= reach_m

    def compute(self, points_xy, bearing_rad, range_m):
        """The heading (rad, base_link) to steer at for a person at (range_m, bearing_rad),
        or None when no heading within max_offset_rad of the bearing is free. Non-finite
        input gives None."""
        if not (math.isfinite(bearing_rad) and math.isfinite(range_m)):
            return None
        pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        pts = pts[np.all(np.isfinite(pts), axis=1)]
        reach = min(self.reach_m, range_m - self.person_clear_m)
        if reach <= 0.0 or self.free(pts, bearing_rad, reach):
            return bearing_rad
        for offset in self.offsets:
            for side in (self.side, -self.side):
                heading = wrap_angle(bearing_rad + side * offset)
                if self.free(pts, heading, reach):
                    self.side = side
                    return heading
        return None
