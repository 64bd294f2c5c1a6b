"""Wall following: a PD-style law on (distance error, angle error) and the corner state machine.

Pure Python, no rospy. Frames: base_link (x forward, y left) for what the robot sees,
odom for what it remembers; metres, radians, m/s, rad/s.

The law, for a wall on side s (+1 left, -1 right) at perpendicular distance d whose
direction relative to the heading is a (perception.wall.WallEstimate.angle_rad):

    w = w_ff + s * kp_dist * clamp(d - distance_m, +-max_dist_error_m) + kp_angle * a
    v = linear_mps * clamp(1 - |a| / slow_angle_rad, min_speed_fraction, 1)

The heading error acts as the derivative of the distance error (d' = -s v sin(-a)),
so this is a PD law on the distance: with v = 0.2 m/s, kp_dist = 4 and kp_angle = 2
the closed loop is about critically damped (s^2 + kp_angle s + kp_dist v).

Corners (WallFollowMachine):
  SEARCH   no wall known on the side: drive straight until one is seen.
  FOLLOW   the law on the tracked wall (perception/wall_track.TrackedWall: the followed
           wall kept in odom; a fit
           that agrees with it is blended in, a glimpse of another wall is ignored, a wall
           lost to missing beams is still followed). A wall ahead within look_ahead_m ->
           INSIDE. Once the robot has driven past the farthest end seen on the wall by
           pass_m -> OUTSIDE.
  INSIDE   an inside corner: turn away from the wall on the arc that ends parallel to the
           wall ahead at distance_m (on the spot once that wall is at distance_m; the wall
           ahead is kept in odom as it turns out of view), until the way has been clear for
           clear_steps steps and a wall on the side runs parallel (or, after 45 degrees of
           turn, up to OVERSHOOT_RAD past parallel) and agrees with the wall that was ahead
           -> FOLLOW.
  OUTSIDE  an outside corner: circle the remembered wall end at radius distance_m, the
           same law with the corner point as the wall (plus the circle's feed-forward
           turn rate), until a wall on the side that runs ahead is parallel again -> FOLLOW.
"""
import math

from warmup_project.geometry import angle_diff, clamp, to_local, to_parent, wrap_half_turn
from warmup_project.perception.wall_track import (DEFAULT_BLEND, DEFAULT_GATE_ANGLE_RAD,
                                                  DEFAULT_GATE_OFFSET_M, TrackedWall)

SEARCH, FOLLOW, INSIDE, OUTSIDE = 'search', 'follow', 'inside', 'outside'
STATES = (SEARCH, FOLLOW, INSIDE, OUTSIDE)

# Defaults (the controller exposes each as a ~param)
DEFAULT_DISTANCE_M = 0.5
DEFAULT_LINEAR_MPS = 0.2
DEFAULT_KP_DIST = 4.0             # rad/s per m of distance error
DEFAULT_KP_ANGLE = 2.0            # rad/s per rad of angle error
DEFAULT_MAX_DIST_ERROR_M = 0.25   # the distance error is clamped: a far wall is approached
                                  # at a bounded angle
DEFAULT_SLOW_ANGLE_RAD = math.radians(60.0)
DEFAULT_MIN_SPEED_FRACTION = 0.25
DEFAULT_LOOK_AHEAD_M = 0.65       # a wall ahead nearer than this is an inside corner
DEFAULT_CLEAR_MARGIN_M = 0.2      # the way is clear again beyond look_ahead_m + this
DEFAULT_CORNER_TURN_RADPS = 1.0   # turn rate at an inside corner
DEFAULT_CORNER_LINEAR_MPS = 0.1   # top speed while turning at an inside corner
DEFAULT_EXIT_ANGLE_RAD = math.radians(8.0)    # a wall this parallel ends a corner
DEFAULT_EXIT_AHEAD_M = 0.3        # ...if it runs at least this far ahead (outside corners)
DEFAULT_PASS_M = 0.0              # drive this far past the wall's end before circling it
DEFAULT_CLEAR_STEPS = 3           # the way ahead must look clear this many steps in a row (beams
                                  # go missing in runs: one scan may miss the wall ahead)
DEFAULT_SWITCH_STEPS = 5          # a different wall while following is believed after this many
                                  # steps in a row; until then the tracked wall is followed
OVERSHOOT_RAD = math.radians(30.0)   # a corner's turn may carry the robot past parallel while
                                     # missing beams hide the wall: a wall found up to this far
                                     # past parallel (on the side the turn carries it to) also
                                     # ends the corner; the law straightens the rest
ARC_MIN_DROP = 0.02               # an inside corner's arc is planned only while the turn left
                                  # still brings the robot this fraction of its radius nearer
MIN_CORNER_TURN_RADPS = 0.15     # the slowest turn rate at the end of an inside corner
CORNER_AGREE_RAD = math.radians(12.0)   # a fit within this angle of the wall that was ahead
CORNER_SAME_M = 0.15                    # ...(and this offset, for a new fit of it) is that wall
MIN_INSIDE_TURN_RAD = math.radians(45.0)  # ...at an inside corner only after this much turn (so
                                          # the wall followed into the corner never qualifies)
MAX_INSIDE_TURN_RAD = 2.0 * math.pi     # an inside corner that has turned this much in all
                                        # has no end it can see: counted in spins (the node
                                        # warns), once a full turn
SWITCH_MAX_ANGLE_RAD = math.radians(35.0)   # ...and only if it runs roughly along the heading
                                            # (a wall across the way is a corner, not a switch)


class WallLaw(object):
    """The PD-style law: (side sign, distance, angle) -> (linear_mps, angular_radps)."""

    def __init__(self, distance_m=DEFAULT_DISTANCE_M, linear_mps=DEFAULT_LINEAR_MPS,
                 kp_dist=DEFAULT_KP_DIST, kp_angle=DEFAULT_KP_ANGLE,
                 max_dist_error_m=DEFAULT_MAX_DIST_ERROR_M,
                 slow_angle_rad=DEFAULT_SLOW_ANGLE_RAD,
                 min_speed_fraction=DEFAULT_MIN_SPEED_FRACTION):
        self.distance_m = distance_m
        self.linear_mps = linear_mps
        self.kp_dist = kp_dist
        self.kp_angle = kp_angle
        self.max_dist_error_m = max_dist_error_m
        self.slow_angle_rad = slow_angle_rad
        self.min_speed_fraction = min_speed_fraction

    def compute(self, side_sign, distance_m, angle_rad, feedforward_radps=0.0):
        error = clamp(distance_m - self.distance_m, -self.max_dist_error_m,
                      self.max_dist_error_m)
        w = feedforward_radps + side_sign * self.kp_dist * error + self.kp_angle * angle_rad
        fraction = clamp(1.0 - abs(angle_rad) / self.slow_angle_rad, self.min_speed_fraction, 1.0)
        return self.linear_mps * fraction, w


def line_seen_from(pose, a_xy, b_xy):
    """(perpendicular distance, direction relative to the heading in [-pi/2, pi/2), as a
    WallEstimate's angle_rad) of the line through a_xy and b_xy (odom) seen from pose."""
    dx, dy = b_xy[0] - a_xy[0], b_xy[1] - a_xy[1]
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return math.hypot(pose.x - a_xy[0], pose.y - a_xy[1]), -math.pi / 2.0
    distance = abs(dx * (pose.y - a_xy[1]) - dy * (pose.x - a_xy[0])) / length
    return distance, wrap_half_turn(math.atan2(dy, dx) - pose.yaw)


def point_as_wall(side_sign, point_xy):
    """A point (base_link) taken as a wall on side s: (distance_m, angle_rad) for the law.

    The angle is the point's bearing minus the side's perpendicular (s * pi/2), so a point
    straight to the side gives 0, exactly as a parallel wall would.
    """
    bearing = math.atan2(point_xy[1], point_xy[0])
    return math.hypot(point_xy[0], point_xy[1]), angle_diff(bearing, side_sign * math.pi / 2.0)


class WallFollowMachine(object):
    """The corner state machine around WallLaw. step() is pure given its inputs.

    step(pose, wall, ahead_m, front_wall=None):
      pose     geometry.Pose2D of base_link in odom (now)
      wall     WallEstimate of the wall on the followed side, in base_link, or None
      ahead_m  free distance straight ahead (perception.wall.free_ahead_m etc.)
      front_wall  WallEstimate of a wall across the way, if one is fitted (inside corners)
    returns (linear_mps, angular_radps). Attributes for drawing and tests: state,
    tracked (TrackedWall in FOLLOW, else None), corner_xy (odom, the outside corner being
    circled, or None), corners (corners completed), transitions (list of (from, to)).
    """

    def __init__(self, side_sign, law=None, look_ahead_m=DEFAULT_LOOK_AHEAD_M,
                 clear_margin_m=DEFAULT_CLEAR_MARGIN_M,
                 corner_turn_radps=DEFAULT_CORNER_TURN_RADPS,
                 corner_linear_mps=DEFAULT_CORNER_LINEAR_MPS,
                 exit_angle_rad=DEFAULT_EXIT_ANGLE_RAD, exit_ahead_m=DEFAULT_EXIT_AHEAD_M,
                 pass_m=DEFAULT_PASS_M, gate_angle_rad=DEFAULT_GATE_ANGLE_RAD,
                 gate_offset_m=DEFAULT_GATE_OFFSET_M, blend=DEFAULT_BLEND,
                 clear_steps=DEFAULT_CLEAR_STEPS, switch_steps=DEFAULT_SWITCH_STEPS):
        if side_sign not in (1.0, -1.0, 1, -1):
            raise ValueError('side_sign must be +1 (left) or -1 (right), got %r' % side_sign)
        self.side_sign = float(side_sign)
        self.law = law or WallLaw()
        self.look_ahead_m = look_ahead_m
        self.clear_margin_m = clear_margin_m
        self.corner_turn_radps = corner_turn_radps
        self.corner_linear_mps = corner_linear_mps
        self.exit_angle_rad = exit_angle_rad
        self.exit_ahead_m = exit_ahead_m
        self.pass_m = pass_m
        self.gate = dict(gate_angle_rad=gate_angle_rad, gate_offset_m=gate_offset_m, blend=blend)
        self.clear_steps = int(clear_steps)
        self.switch_steps = int(switch_steps)
        self.reset()

    def reset(self):
        self.state = SEARCH
        self.tracked = None
        self.corner_xy = None
        self.corners = 0
        self.transitions = []
        self._clear_count = 0
        self._other_count = 0
        self._entry_yaw = None
        self._last_yaw = None
        self._inside_turn_rad = 0.0
        self.spins = 0              # full turns made in inside corners that did not end

    def _go(self, state):
        if state != self.state:
            self.transitions.append((self.state, state))
            if self.state in (INSIDE, OUTSIDE) and state == FOLLOW:
                self.corners += 1
            self.state = state
        if state != FOLLOW:
            self.tracked = None
        if state != OUTSIDE:
            self.corner_xy = None
        self._clear_count = self._other_count = 0
        self._entry_yaw = self._last_yaw = None
        self._inside_turn_rad = 0.0
        self._corner_line = None

    def _aligned(self, wall, turn_sign, need_ahead, allow_overshoot=True, allow_near=False):
        """A corner's end: the wall on the side runs parallel (or just past it, the way the
        turn of sign turn_sign carries it), about distance_m away (within max_dist_error_m:
        not the far side of a room, seen slanted through the corner; with allow_near, any
        nearer too: the law takes the robot out to distance_m) and, if need_ahead, runs on
        ahead of the robot."""
        off = wall.distance_m - self.law.distance_m if wall is not None else math.inf
        if off > self.law.max_dist_error_m or (not allow_near and
                                               off < -self.law.max_dist_error_m):
            return False
        past = -turn_sign * wall.angle_rad       # > 0: the turn has gone past parallel
        if abs(wall.angle_rad) > self.exit_angle_rad and not (
                allow_overshoot and 0.0 < past <= OVERSHOOT_RAD):
            return False
        return (not need_ahead) or wall.end_xy[0] >= self.exit_ahead_m

    def _same_line(self, pose, line):
        """Whether a new fit of the wall across the way (odom) is the corner's wall."""
        d_old, a_old = line_seen_from(pose, *self._corner_line)
        d_new, a_new = line_seen_from(pose, *line)
        return abs(wrap_half_turn(a_new - a_old)) <= CORNER_AGREE_RAD and \
            abs(d_new - d_old) <= CORNER_SAME_M

    def _agrees_with_corner(self, pose, wall):
        """An inside corner ends on the wall that was ahead: a side fit at odds with it (a
        few points of both walls near the corner make a slanted line) does not end it."""
        if self._corner_line is None:
            return True
        _, angle = line_seen_from(pose, *self._corner_line)
        return abs(wrap_half_turn(wall.angle_rad - angle)) <= CORNER_AGREE_RAD

    def _follow(self, pose, wall):
        """Enter or stay in FOLLOW on this fit; returns the command."""
        self._go(FOLLOW)
        if self.tracked is None:
            self.tracked = TrackedWall(pose, wall, **self.gate)
        return self._follow_tracked(pose)

    def _follow_tracked(self, pose):
        d, a = self.tracked.seen_from(pose)
        return self.law.compute(self.side_sign, d, a)

    def _passed_end(self, pose):
        t = self.tracked
        return t is not None and t.end_was_ahead and t.passed_end_m(pose) > self.pass_m

    def _start_outside(self, pose):
        corner = self.tracked.end_xy
        self._go(OUTSIDE)
        self.corner_xy = corner
        return self._circle(pose)

    def _circle(self, pose):
        s = self.side_sign
        d, a = point_as_wall(s, to_local(pose, self.corner_xy))
        v, _ = self.law.compute(s, d, a)
        return self.law.compute(s, d, a, feedforward_radps=s * v / self.law.distance_m)

    def _corner_arc(self, gap_m, turn_left_rad):
        """An inside corner's command: the arc that ends parallel to the wall ahead at
        distance_m. gap_m: how much nearer the wall ahead must come; turn_left_rad: the turn
        still to make (the wall ahead's angle to the heading). Turning by turn_left_rad on
        an arc of radius R brings the robot R (1 - cos(turn_left_rad)) nearer that wall, so
        R = gap_m / (1 - cos(turn_left_rad)). The turn rate is corner_turn_radps, easing off
        (kp_angle per rad, at least MIN_CORNER_TURN_RADPS) over the last of the turn so as
        not to overshoot; v = w R within corner_linear_mps (a far wall is first approached
        at a gentler turn). At distance_m already (gap_m <= 0): turn on the spot."""
        s = self.side_sign
        w = min(self.corner_turn_radps,
                max(MIN_CORNER_TURN_RADPS, self.law.kp_angle * turn_left_rad))
        drop = 1.0 - math.cos(min(turn_left_rad, math.pi / 2.0))
        if gap_m <= 0.0 or self.corner_linear_mps <= 0.0:
            return 0.0, -s * w
        if drop < ARC_MIN_DROP:     # nearly parallel, still too far: finish the turn gently
            return self.corner_linear_mps, -s * w
        radius = gap_m / drop
        v = min(self.corner_linear_mps, w * radius)
        return v, -s * v / radius

    def step(self, pose, wall, ahead_m, front_wall=None):
        """One step; front_wall: the WallEstimate (base_link) of a wall across the way, if
        one is fitted (an inside corner's arc is planned on it; it is remembered in odom
        while it turns out of view)."""
        s = self.side_sign
        if self.state == SEARCH:
            if ahead_m < self.look_ahead_m:
                self._go(INSIDE)
            elif wall is not None:
                return self._follow(pose, wall)
            else:
                return self.law.linear_mps, 0.0

        if self.state == FOLLOW:
            if ahead_m < self.look_ahead_m:
                self._go(INSIDE)
            else:
                if wall is not None:
                    if self.tracked.agrees(pose, wall):
                        self.tracked.update(pose, wall)
                        self._other_count = 0
                    elif abs(wall.angle_rad) <= SWITCH_MAX_ANGLE_RAD:
                        self._other_count += 1
                        if self._other_count >= self.switch_steps:   # it really is another wall
                            self.tracked = TrackedWall(pose, wall, **self.gate)
                            self._other_count = 0
                if self._passed_end(pose):
                    return self._start_outside(pose)
                return self._follow_tracked(pose)

        if self.state == INSIDE:
            if self._entry_yaw is None:
                self._entry_yaw = pose.yaw
            turned = abs(angle_diff(pose.yaw, self._entry_yaw))
            if self._last_yaw is not None:
                self._inside_turn_rad += abs(angle_diff(pose.yaw, self._last_yaw))
            self._last_yaw = pose.yaw
            if self._inside_turn_rad >= MAX_INSIDE_TURN_RAD:
                self.spins += 1
                self._inside_turn_rad = 0.0
            clear = ahead_m > self.look_ahead_m + self.clear_margin_m
            self._clear_count = self._clear_count + 1 if clear else 0
            if front_wall is not None:      # the wall across the way, kept in odom
                line = (to_parent(pose, front_wall.start_xy), to_parent(pose, front_wall.end_xy))
                if self._corner_line is None or self._same_line(pose, line):
                    self._corner_line = line
            # a wall beside nearer than the band ends the corner too (a start deep in a
            # corner: turning on the spot there never brings it out to distance_m)
            if self._clear_count >= self.clear_steps and self._aligned(
                    wall, -s, need_ahead=False, allow_overshoot=turned >= MIN_INSIDE_TURN_RAD,
                    allow_near=True) and self._agrees_with_corner(pose, wall):
                return self._follow(pose, wall)
            if self._corner_line is not None:
                front_m, angle = line_seen_from(pose, *self._corner_line)
                return self._corner_arc(min(front_m, ahead_m) - self.law.distance_m, abs(angle))
            return self._corner_arc(ahead_m - self.law.distance_m,
                                    max(0.0, math.pi / 2.0 - turned))

        # OUTSIDE: circle the corner
        if ahead_m < self.look_ahead_m:
            self._go(INSIDE)
            return 0.0, -s * self.corner_turn_radps
        if self._aligned(wall, s, need_ahead=True):
            return self._follow(pose, wall)
        return self._circle(pose)
