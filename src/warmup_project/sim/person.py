"""A walking pair of legs for the simulator.

The person walks its world's path (world.PersonConfig) at a constant speed,
waypoint to waypoint from the first, waits at a waypoint for its pause, and
either loops back to the first waypoint or stays at the last. Its two legs
are circles of leg_radius_m, leg_separation_m apart (centre to centre) across
its walking direction; the laser sees them and the robot bumps into them.

A person never walks into the robot: a step that would make a leg overlap the
robot's body is cut short where the leg touches, and the person waits there
until the way is free (the robot's switches close while the leg touches); one
already too near (the robot came to them) walks on when the step takes them away.
A walker given keep_m (the world's other walkers) stops that far short of the body
instead: a passer-by waits for a robot in their way, they do not push against it.
Walls are the world author's business: the path should keep clear of them.

No rospy here. Units: m, s, rad; positions in the world frame.
"""
import math

import numpy as np

BISECTION_STEPS = 12
ARRIVED_M = 1e-9        # nearer than this to a waypoint counts as being there
MIN_WALK_M = 1e-3       # a walk (the loop closed) shorter than this is standing still: walking
                        # round a loop of a micrometre would take millions of laps a tick


class Person(object):
    """The person's state. Read after step(): x, y, heading_rad, speed_mps (actual),
    blocked (the robot stopped it), waiting (pausing at a waypoint), legs() (2, 3)."""

    def __init__(self, config, keep_m=0.0):
        self.config = config
        self.keep_m = keep_m
        self.reset()

    def reset(self):
        """Back to the first waypoint, facing the second."""
        path = self.config.path
        # the path and pauses as plain floats: _walk reads them every tick
        self._path = [(float(x), float(y)) for x, y in path]
        self._pauses = [float(p) for p in self.config.pauses_s]
        self.x, self.y = float(path[0][0]), float(path[0][1])
        self.target = 1 % len(path)
        self.heading_rad = self._heading_to(self.target) if len(path) > 1 else 0.0
        self.pause_left_s = float(self.config.pauses_s[0])
        legs_m = np.hypot(*np.diff(np.vstack((path, path[:1])), axis=0).T)
        self.finished = float(legs_m.sum()) <= MIN_WALK_M   # nowhere to walk
        self.blocked = False
        self.speed_mps = 0.0

    @property
    def reach_m(self):
        """How far the legs reach from the centre: half their separation and a leg's radius."""
        return 0.5 * self.config.leg_separation_m + self.config.leg_radius_m

    @property
    def waiting(self):
        return self.pause_left_s > 0.0

    def legs(self, x=None, y=None, heading_rad=None):
        """(2, 3) x, y, r of the left and right leg (of the current pose by default)."""
        return np.array(self._leg_rows(self.x if x is None else x, self.y if y is None else y,
                                       self.heading_rad if heading_rad is None else heading_rad))

    def _leg_rows(self, x, y, heading_rad):
        """legs() as two (x, y, r) tuples of floats."""
        half = 0.5 * self.config.leg_separation_m
        # left of the walking direction is heading + pi/2
        ox, oy = -math.sin(heading_rad) * half, math.cos(heading_rad) * half
        r = self.config.leg_radius_m
        return ((x + ox, y + oy, r), (x - ox, y - oy, r))

    def step(self, dt_s, robot_xy, robot_radius_m, discs=()):
        """Walk dt_s seconds, unless the robot (a disc at robot_xy) is in the way, or (with
        keep_m) one of discs, (x, y, r) of others (the person, whom another walker never
        walks through: two people in one place are one cluster no tracker can part)."""
        discs = [(robot_xy[0], robot_xy[1], robot_radius_m)] + list(discs)
        self.blocked = False
        self.speed_mps = 0.0
        if self.pause_left_s > 0.0:
            self.pause_left_s = max(0.0, self.pause_left_s - dt_s)
            return
        if self.finished:
            return
        x, y, heading, target, pause, finished = self._walk(dt_s * self.config.speed_mps)
        gap = self._gap(x, y, heading, discs)
        now = self._gap(self.x, self.y, self.heading_rad, discs) if gap < 0.0 else 0.0
        if gap < 0.0 and now < 0.0 and gap <= now:
            self.blocked = True
            return        # already too near, and this step comes no further: wait
        if gap < 0.0 <= now:
            self.blocked = True
            low, high = 0.0, 1.0
            for _ in range(BISECTION_STEPS):
                mid = 0.5 * (low + high)
                probe = self._walk(dt_s * self.config.speed_mps * mid)
                if self._gap(probe[0], probe[1], probe[2], discs) >= 0.0:
                    low = mid
                else:
                    high = mid
            x, y, heading, target, pause, finished = self._walk(
                dt_s * self.config.speed_mps * low)
        moved = math.hypot(x - self.x, y - self.y)
        self.speed_mps = moved / dt_s if dt_s > 0.0 else 0.0
        self.x, self.y, self.heading_rad = x, y, heading
        self.target, self.pause_left_s, self.finished = target, pause, finished

    def _walk(self, distance_m):
        """Where distance_m of walking along the path leads, without changing the state.

        Returns (x, y, heading_rad, target index, pause_left_s, finished); a waypoint
        with a pause stops the walk there.
        """
        path, pauses = self._path, self._pauses
        x, y, heading, target = self.x, self.y, self.heading_rad, self.target
        left = distance_m
        while left > 0.0:
            tx, ty = path[target]
            gap = math.hypot(tx - x, ty - y)
            if gap > ARRIVED_M:
                heading = math.atan2(ty - y, tx - x)
            if gap > left:
                return (x + (tx - x) * left / gap, y + (ty - y) * left / gap, heading, target,
                        0.0, False)
            x, y, left = tx, ty, left - gap
            arrived = target
            if target == len(path) - 1 and not self.config.loop:
                return x, y, heading, target, pauses[arrived], True
            target = (target + 1) % len(path)
            if pauses[arrived] > 0.0:
                return x, y, heading, target, pauses[arrived], False
        return x, y, heading, target, 0.0, False

    def _heading_to(self, index):
        tx, ty = self.config.path[index]
        return math.atan2(ty - self.y, tx - self.x)

    def _gap(self, x, y, heading, discs):
        """Gap (m) between the legs at this pose and the nearest of discs, (x, y, r) each,
        less keep_m; negative: too near (overlap, for keep_m 0)."""
        return min(math.hypot(lx - dx, ly - dy) - lr - dr
                   for lx, ly, lr in self._leg_rows(x, y, heading)
                   for dx, dy, dr in discs) - self.keep_m
