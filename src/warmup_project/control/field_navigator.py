"""The obstacle-avoidance navigator: the potential field over time, and its escape.

Local minima (`FieldNavigator`, the field of perception/field.py with its dead-ahead fix
and this escape): a `ProgressMonitor` watches the distance to the
goal; when it has fallen by less than min_progress_m over window_s the robot is in a local
minimum (a U-shaped trap, a dead end), and the navigator follows the obstacle
boundary (`boundary_force`) on one side, as the Bug algorithms do, until it is nearer the goal
than where it got stuck and the way to the goal is clear, or until escape_max_s. A second escape
from the same trap goes the other way round.
improved=False is the original: the plain field, no memory. Pure: no rospy.
"""
from collections import namedtuple

import numpy as np

from warmup_project.perception.field import (FOLLOW_GAIN, FOLLOW_M, Forces, boundary_force,
                                             escape_side, norm)

WINDOW_S = 4.0                 # progress is judged over this window
MIN_PROGRESS_M = 0.15          # less progress toward the goal than this over the window = stuck
ESCAPE_MIN_S = 2.0             # an escape lasts at least this long
ESCAPE_MAX_S = 20.0            # and at most this long
LEAVE_MARGIN_M = 0.05          # leave the boundary when this much nearer the goal than when stuck
SAME_TRAP_M = 0.5              # a new minimum within this of the last one is the same trap
MIN_ESCAPE_FORCE = 0.5         # an escape drives at least at this fraction of full attraction


class ProgressMonitor(object):
    """Stuck when the distance to the goal fell by less than min_progress_m over window_s."""

    def __init__(self, window_s=WINDOW_S, min_progress_m=MIN_PROGRESS_M):
        self.window_s = window_s
        self.min_progress_m = min_progress_m
        self.history = []        # (time_s, goal_distance_m), oldest first

    def reset(self):
        self.history = []

    def update(self, now_s, goal_distance_m):
        """Record one sample; True when stuck."""
        if self.history and now_s < self.history[-1][0]:
            self.history = []            # time went backwards (a sim reset)
        self.history.append((now_s, goal_distance_m))
        while len(self.history) > 1 and now_s - self.history[1][0] >= self.window_s:
            self.history.pop(0)
        t0, d0 = self.history[0]
        if now_s - t0 < self.window_s:
            return False
        best = min(d for _, d in self.history)
        return d0 - best < self.min_progress_m


NavState = namedtuple('NavState', 'forces mode side')
NavState.__doc__ = """One navigator step: forces (Forces; in ESCAPE mode total is the boundary
direction scaled to the attraction), mode ('field' or 'escape'), side (LEFT/RIGHT/0)."""
FIELD, ESCAPE = 'field', 'escape'


class FieldNavigator(object):
    """The field with its two fixes, over time: update(now_s, points_xy, goal_xy) -> NavState.

    Holds the small state the fixes need: the side chosen for an obstacle dead ahead (kept
    while the way stays blocked), the progress monitor and the escape in progress.
    improved=False is the original: the plain field, no memory.
    """

    def __init__(self, field, monitor=None, improved=True, follow_m=FOLLOW_M,
                 follow_gain=FOLLOW_GAIN, escape_min_s=ESCAPE_MIN_S, escape_max_s=ESCAPE_MAX_S,
                 leave_margin_m=LEAVE_MARGIN_M, same_trap_m=SAME_TRAP_M):
        self.field = field
        self.monitor = monitor if monitor is not None else ProgressMonitor()
        self.improved = improved
        self.follow_m = follow_m
        self.follow_gain = follow_gain
        self.escape_min_s = escape_min_s
        self.escape_max_s = escape_max_s
        self.leave_margin_m = leave_margin_m
        self.same_trap_m = same_trap_m
        self.reset()

    def reset(self):
        self.mode = FIELD
        self.side = 0                # the pinned side for an obstacle dead ahead
        self.escape_side = 0
        self.escape_start_s = None
        self.stuck_distance_m = None
        self.last_trap = None        # (goal distance at the trap, side used)
        self.escapes = 0
        self.monitor.reset()

    def update(self, now_s, points_xy, goal_xy):
        g = np.asarray(goal_xy, dtype=float).reshape(2)
        dist = norm(g)
        if not self.improved:                 # the original: attraction plus repulsion, no more
            att, rep = self.field.attractive(g), self.field.repulsive(points_xy)
            return NavState(Forces(att, rep, att + rep), FIELD, 0)
        if self.mode == ESCAPE:
            state = self._escape_step(now_s, points_xy, g, dist)
            if state is not None:
                return state
        forces = self._field_step(points_xy, g)
        if self.monitor.update(now_s, dist):
            self._start_escape(now_s, points_xy, g, dist)
            state = self._escape_step(now_s, points_xy, g, dist)
            if state is not None:
                return state
        return NavState(forces, FIELD, self.side)

    def _field_step(self, points_xy, g):
        rep = self.field.repulsive(points_xy)
        att = self.field.attractive(g)
        total, side = self.field.steer(points_xy, g, att + rep, self.side)
        self.side = side                  # kept while blocked, forgotten once clear
        return Forces(att, rep, total)

    def _start_escape(self, now_s, points_xy, g, dist):
        side = escape_side(points_xy, g, self.side)
        if self.last_trap is not None and abs(self.last_trap[0] - dist) < self.same_trap_m:
            side = -self.last_trap[1]         # the same trap again: go the other way round
        self.mode = ESCAPE
        self.escape_side = side
        self.escape_start_s = now_s
        self.stuck_distance_m = dist
        self.last_trap = (dist, side)
        self.escapes += 1

    def _escape_step(self, now_s, points_xy, g, dist):
        """The boundary-following force, or None (and back to FIELD) when the escape ends."""
        elapsed = now_s - self.escape_start_s
        direction = boundary_force(points_xy, self.escape_side, self.follow_m, self.follow_gain)
        nearer = dist < self.stuck_distance_m - self.leave_margin_m
        clear = self.field.blocked(points_xy, g, min(self.field.ahead_m, dist)) is None
        if direction is None or elapsed < 0.0 or elapsed > self.escape_max_s or \
                (elapsed >= self.escape_min_s and nearer and clear):
            self.mode = FIELD
            self.side = 0
            self.monitor.reset()
            return None
        att = self.field.attractive(g)
        rep = self.field.repulsive(points_xy)
        total = direction * max(norm(att), self.field.attract_gain * MIN_ESCAPE_FORCE)
        return NavState(Forces(att, rep, total), ESCAPE, self.escape_side)

