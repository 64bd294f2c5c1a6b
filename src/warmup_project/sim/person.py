"""A walking pair of legs for the simulator.

The person walks its world's path (world.PersonConfig) at a constant speed,
waypoint to waypoint from the first, waits at a waypoint for its pause, and
either loops back to the first waypoint or stays at the last. Its two legs
are circles of leg_radius_m, leg_separation_m apart (centre to centre) across
its walking direction; the laser sees them and the robot bumps into them.

A person never walks into the robot. Without round_robot, a step that would make a leg
overlap the robot's body is cut short where the leg touches, and the person waits there
until the way is free (the robot's switches close while the leg touches); one already too
near (the robot came to them) walks on when the step takes them away (SimCore's person
where the world sets bumps_into_robot). With round_robot (SimCore's person otherwise),
they walk round the robot as round another walker (below): where no
way round is free they wait where they are, so they never walk up to touch it (the robot
may still drive into them). A robot ahead on their next waypoint is waited for, up to
ROBOT_PATIENCE_S, and then the waypoint counts as reached, as for a passer-by standing on it
(below): a robot passing over it moves on, but a follower stops when the person stops, and
each would wait for the other.
A walker given keep_m (the world's other walkers) stops that far short of the body
instead: a passer-by waits for a robot in their way, they do not push against it; and so
they wait for the person (discs). Each disc is judged on its own: a step away from the
robot does not take a passer-by on into the person beside it.
The person walks round another walker in their way (walkers, their centres): once their
way on passes nearer than PASS_M (centre to centre) to someone within PASS_LOOK_M, they
turn off it by the least angle that keeps it clear, turning as they come and then walking
round them along the circle of PASS_M, the other way round where the robot's body is in
the way round; where neither is free they wait. Of several, they walk round the nearest
one ahead in their way (a follower close behind holds no one up), and keep PASS_M from
each. A waypoint within PASS_M of a passer-by in the way counts as reached once the person
is within PASS_M + PASS_ARRIVE_M of it. Without this, a person whose way a waiting
passer-by stood on walked into them: two people in one place, one cluster no tracker can
part. Known limit: two walkers standing less than 2 PASS_M apart across the way are walked
round one at a time, and the person may wait for ever at the second (2 of 300 random
paths with one or two standing walkers; the person scenes have one passer-by, and the
robot).
Walls are the world author's business: the path should keep clear of them.

No rospy here. Units: m, s, rad; positions in the world frame.
"""
import math

import numpy as np

from warmup_project.geometry import point_segment_distance, wrap_angle

BISECTION_STEPS = 12
ARRIVED_M = 1e-9        # nearer than this to a waypoint counts as being there
MIN_WALK_M = 1e-3       # a walk (the loop closed) shorter than this is standing still: walking
                        # round a loop of a micrometre would take millions of laps a tick
PASS_M = 0.5            # the person passes another walker this far apart, centre to centre:
                        # shoulder to shoulder (side by side, the legs' surfaces 0.13 m apart)
PASS_LOOK_M = 0.3       # the person turns off once their way passes nearer than PASS_M to
                        # someone this far on: they turn as they come, not on the spot
PASS_TURNS_RAD = tuple(math.radians(d) for d in range(90, 181, 15))
                        # already nearer than PASS_M: the step turned this far from them
PASS_ARRIVE_M = 0.05    # a waypoint someone stands on is reached this much beyond PASS_M
PASS_TOLERANCE_M = 1e-6     # a step along a tangent, or the circle, may end this far inside
ROBOT_PATIENCE_S = 3.0  # a robot on the next waypoint is waited for this long, then the waypoint
                        # counts as reached: a robot backing across it at 0.3 m/s is off it in
                        # about 2 s, and a follower never leaves it while the person waits


class Person(object):
    """The person's state. Read after step(): x, y, heading_rad, speed_mps (actual),
    blocked (the robot stopped it, or someone with no way round them), waiting (pausing at
    a waypoint), legs() (2, 3)."""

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
        self.round_side = None      # walking round someone: +1 turned anticlockwise from them
        self.robot_wait_s = 0.0     # how long the robot has stood on the next waypoint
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

    def step(self, dt_s, robot_xy, robot_radius_m, discs=(), walkers=(), round_robot=False):
        """Walk dt_s seconds, unless the robot (a disc at robot_xy) is in the way, or (with
        keep_m) one of discs, (x, y, r) of others (the person, whom another walker never
        walks through: two people in one place are one cluster no tracker can part).
        walkers, (x, y) of the other walkers' centres, are walked round (PASS_M); with
        round_robot, so is the robot (SimCore's person, unless the world's bumps_into_robot),
        but a robot on the waypoint is
        waited for, up to ROBOT_PATIENCE_S, before the waypoint counts as reached."""
        walkers = list(walkers) + ([(robot_xy[0], robot_xy[1])] if round_robot else [])
        discs = [(robot_xy[0], robot_xy[1], robot_radius_m)] + list(discs)
        self.blocked = False
        self.speed_mps = 0.0
        waited_s, self.robot_wait_s = self.robot_wait_s, 0.0
        if self.pause_left_s > 0.0:
            self.pause_left_s = max(0.0, self.pause_left_s - dt_s)
            return
        if self.finished:
            return
        x, y, heading, target, pause, finished = self._walk(dt_s * self.config.speed_mps)
        if walkers and (_apart_m(x, y, walkers) < PASS_M or self._in_way(walkers)):
            wx, wy = self._in_the_way(walkers)      # the one _round walks round
            tx, ty = self._path[self.target]
            robot = round_robot and (wx, wy) == walkers[-1]
            if math.hypot(tx - wx, ty - wy) < PASS_M and \
                    math.hypot(tx - self.x, ty - self.y) <= PASS_M + PASS_ARRIVE_M:
                ahead = self._ahead(wx, wy)
                if robot and ahead and waited_s < ROBOT_PATIENCE_S:
                    self.robot_wait_s = waited_s + dt_s
                    self.blocked = True
                    return    # the robot ahead, on the waypoint: it may move on; wait for it
                if not robot or ahead:
                    # they stand on the waypoint: this is as near it as the person comes
                    self._move_to(self.x, self.y, self.heading_rad, *self._arrive(), dt_s=dt_s)
                    return
            step = self._round(dt_s * self.config.speed_mps, walkers, discs)
            if step is None:
                self.blocked = True
                return        # no way round, or the robot in the way round: wait
            self._move_to(*step, dt_s=dt_s)
            return
        self.round_side = None
        gaps = self._gaps(x, y, heading, discs)
        nows = self._gaps(self.x, self.y, self.heading_rad, discs) if min(gaps) < 0.0 \
            else gaps
        if any(gap < 0.0 and now < 0.0 and gap <= now for gap, now in zip(gaps, nows)):
            self.blocked = True
            return        # already too near one, and this step comes no further: wait
        clear = [d for d, now in zip(discs, nows) if now >= 0.0]
        if any(gap < 0.0 <= now for gap, now in zip(gaps, nows)):
            self.blocked = True
            low, high = 0.0, 1.0
            for _ in range(BISECTION_STEPS):
                mid = 0.5 * (low + high)
                probe = self._walk(dt_s * self.config.speed_mps * mid)
                if self._gap(probe[0], probe[1], probe[2], clear) >= 0.0:
                    low = mid
                else:
                    high = mid
            x, y, heading, target, pause, finished = self._walk(
                dt_s * self.config.speed_mps * low)
        self._move_to(x, y, heading, target, pause, finished, dt_s)

    def _move_to(self, x, y, heading, target, pause, finished, dt_s):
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

    def _arrive(self):
        """(target index, pause_left_s, finished) on arriving at the target waypoint, as
        _walk arrives at one."""
        arrived = self.target
        if arrived == len(self._path) - 1 and not self.config.loop:
            return arrived, self._pauses[arrived], True
        return (arrived + 1) % len(self._path), self._pauses[arrived], False

    def _heading_to(self, index):
        tx, ty = self.config.path[index]
        return math.atan2(ty - self.y, tx - self.x)

    def _in_way(self, walkers):
        """True when the way on to the next waypoint passes nearer than PASS_M to one of
        walkers within PASS_LOOK_M."""
        tx, ty = self._path[self.target]
        gap = math.hypot(tx - self.x, ty - self.y)
        if gap <= 0.0:
            return False
        look = min(gap, PASS_LOOK_M) / gap
        way = (self.x, self.y, self.x + look * (tx - self.x), self.y + look * (ty - self.y))
        return any(point_segment_distance(w, way) < PASS_M for w in walkers)

    def _in_the_way(self, walkers):
        """Of walkers, the nearest ahead (towards the next waypoint) whose way on passes within
        PASS_M (_in_way), else the nearest (a follower close behind is not the one in the
        way of a passer-by ahead)."""
        ahead = [w for w in walkers if self._in_way([w]) and self._ahead(*w)]
        return _nearest(self.x, self.y, ahead or walkers)

    def _ahead(self, x, y):
        """Whether (x, y) lies ahead of the person, towards their next waypoint."""
        tx, ty = self._path[self.target]
        return (x - self.x) * (tx - self.x) + (y - self.y) * (ty - self.y) > 0.0

    def _round(self, distance_m, walkers, discs):
        """A step of up to distance_m round the nearest of walkers, (x, y) each, as
        (x, y, heading_rad, target, pause_left_s, finished): toward the next waypoint
        where that way keeps PASS_M from them, else along the nearer tangent to the circle
        of PASS_M round them (the person turns as they come and walks round them), or the
        further one if that comes nearer one of discs (the robot); already nearer than
        PASS_M, toward the waypoint if that goes away from them, else the step turned least
        from them (90 degrees, on to 180) that does not come nearer. The side taken
        (round_side) is kept till the way is clear, and changed only where it comes nearer
        the robot (taking the nearer side each step, they stepped to and fro for ever
        beside a robot on it). None where no step is free."""
        tx, ty = self._path[self.target]
        toward = math.atan2(ty - self.y, tx - self.x)
        to_target = math.hypot(tx - self.x, ty - self.y)
        if to_target <= 0.0:        # on the waypoint (a path may repeat one)
            return (self.x, self.y, self.heading_rad) + self._arrive()
        distance_m = min(distance_m, to_target)
        if distance_m <= 0.0:
            return None
        wx, wy = self._in_the_way(walkers)
        d = math.hypot(self.x - wx, self.y - wy)
        to_them = math.atan2(wy - self.y, wx - self.x)
        off = wrap_angle(toward - to_them)
        first = self.round_side if self.round_side is not None else (1.0 if off >= 0.0 else -1.0)
        sides = [first, -first]
        if distance_m >= to_target and _apart_m(tx, ty, walkers) >= PASS_M:
            headings = [toward]             # the waypoint, clear of them, this step
        elif d > PASS_M:
            # the least turn that keeps the way on PASS_LOOK_M clear of the circle of PASS_M
            # round them: to the circle PASS_LOOK_M on, or along the tangent where that
            # touches the circle nearer than that (both agree in between)
            if math.sqrt(d * d - PASS_M ** 2) > PASS_LOOK_M:
                k = (d * d + PASS_LOOK_M ** 2 - PASS_M ** 2) / (2.0 * PASS_LOOK_M * d)
                cone = math.acos(min(1.0, k))
            else:
                cone = math.asin(PASS_M / d)
            headings = [toward] if abs(off) >= cone else \
                [(to_them + side * cone, side) for side in sides]
        elif abs(off) >= 0.5 * math.pi:
            headings = [toward]             # already too near: the way on goes away
        else:
            headings = [(to_them + side * turn, side) for side in sides
                        for turn in PASS_TURNS_RAD]
        apart_now = [math.hypot(self.x - cx, self.y - cy) for cx, cy in walkers]
        gaps_now = self._gaps(self.x, self.y, self.heading_rad, discs)
        for heading in headings:
            heading, side = heading if isinstance(heading, tuple) else (heading, None)
            x = self.x + distance_m * math.cos(heading)
            y = self.y + distance_m * math.sin(heading)
            # each walker on its own: no nearer than PASS_M, unless already and no nearer
            if any(apart < PASS_M - PASS_TOLERANCE_M and apart <= now for apart, now in zip(
                    (math.hypot(x - cx, y - cy) for cx, cy in walkers), apart_now)):
                continue
            if any(gap < 0.0 and gap <= now
                   for gap, now in zip(self._gaps(x, y, heading, discs), gaps_now)):
                continue
            if side is None and distance_m >= to_target:
                return (tx, ty, heading) + self._arrive()
            if side is not None:
                self.round_side = side
            return x, y, heading, self.target, 0.0, False
        return None

    def _gap(self, x, y, heading, discs):
        """Gap (m) between the legs at this pose and the nearest of discs, (x, y, r) each,
        less keep_m; negative: too near (overlap, for keep_m 0)."""
        return min(self._gaps(x, y, heading, discs))

    def _gaps(self, x, y, heading, discs):
        """_gap to each of discs."""
        legs = self._leg_rows(x, y, heading)
        return [min(math.hypot(lx - dx, ly - dy) - lr for lx, ly, lr in legs) - dr - self.keep_m
                for dx, dy, dr in discs]


def _nearest(x, y, centres):
    """The nearest of centres, (x, y) each, to (x, y)."""
    return min(centres, key=lambda c: math.hypot(x - c[0], y - c[1]))


def _apart_m(x, y, centres):
    """Distance (m) from (x, y) to the nearest of centres, (x, y) each."""
    return min(math.hypot(x - cx, y - cy) for cx, cy in centres)
