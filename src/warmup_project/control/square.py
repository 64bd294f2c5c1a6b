"""Drive a polygon on odometry: the original's five states as a pure sequencer.

    CALC_FORWARD -> MOVE_FORWARD -> CALC_TURN -> MOVE_TURN -> (next side) ... -> STOP

The plan is fixed when the first pose arrives after reset(), or by plan(pose, offset) with
the first side turned offset from the robot's heading (control/square_fit.py: where the
square fits; the robot turns to it first, and its last turn brings it back to the heading
it started with): corner k of the square and the heading of side k are computed once, in
the odometry frame, from that start pose. A CALC state reads its target off the plan (the end of side k, or the heading
of side k+1), so errors do not add up from side to side as they do when each target
is "the current pose plus one side". Improvements on the original, which stopped
0.2 m and 8 degrees short and compared angles unwrapped:

- every angle is wrapped (geometry.angle_diff), so headings near +-pi are no special case;
- speed falls off on approach: min(max, sqrt(2 a d), k d) with a floor, i.e. a constant
  deceleration a while far (the fastest stop the robot can make) and a proportional tail
  near the target, so it arrives slowly without creeping for long;
- the heading is held while driving: the robot steers toward the side's line
  (heading error plus atan of the cross-track error), and drives slower when facing away;
- a side is done when the along-track distance left is within the tolerance (an overshoot
  also ends it), a turn when the wrapped heading error is within its tolerance.

Pure: no rospy. step(pose) -> (state, linear_mps, angular_radps), pose = (x, y, yaw) in odom.
"""
import math
from collections import namedtuple

from warmup_project.geometry import angle_diff, clamp, wrap_angle

CALC_FORWARD = 'CALC_FORWARD'
MOVE_FORWARD = 'MOVE_FORWARD'
CALC_TURN = 'CALC_TURN'
MOVE_TURN = 'MOVE_TURN'
STOP = 'STOP'
STATES = (CALC_FORWARD, MOVE_FORWARD, CALC_TURN, MOVE_TURN, STOP)
TURN_SIGN = {'left': 1.0, 'right': -1.0}

SquareConfig = namedtuple('SquareConfig', (
    'side_m sides turn linear_mps angular_radps position_tolerance_m angle_tolerance_rad '
    'min_linear_mps linear_gain linear_decel_mps2 min_angular_radps angular_gain '
    'angular_decel_radps2 heading_gain cross_track_gain max_hold_radps'))
SquareConfig.__new__.__defaults__ = (
    1.0, 4, 'left', 0.3, 2.0, 0.005, 0.01,
    0.03, 3.0, 0.5, 0.1, 4.0, 6.0, 3.0, 3.0, 0.6)
SquareConfig.__doc__ = """The square and how to drive it (units in the names; defaults as listed):
side_m 1.0, sides 4, turn 'left' or 'right', linear_mps 0.3 (top speed), angular_radps 2.0
(top turn rate), position_tolerance_m 0.005, angle_tolerance_rad 0.01, min_linear_mps 0.03
(speed floor near the target), linear_gain 3.0 (1/s, proportional tail), linear_decel_mps2 0.5
(approach deceleration), min_angular_radps 0.1, angular_gain 4.0 (1/s), angular_decel_radps2
6.0, heading_gain 3.0 (1/s, heading hold), cross_track_gain 3.0 (1/m: atan of it times the
cross-track error is the steering toward the line), max_hold_radps 0.6 (turn-rate cap of the
heading hold)."""

Target = namedtuple('Target', 'kind x y yaw')
Target.__doc__ = """The current target in odom: kind 'point' (drive to x, y along heading yaw)
or 'heading' (turn in place at x, y to yaw)."""


def approach_speed(remaining, top, floor, gain, decel):
    """Speed for a remaining distance (or angle) >= 0: min(top, sqrt(2 decel d), gain d),
    never below floor."""
    remaining = max(remaining, 0.0)
    return clamp(min(math.sqrt(2.0 * decel * remaining), gain * remaining), floor, top)


def plan_polygon(start_pose, side_m, sides, turn_sign):
    """Corners (sides + 1 points, the first the start) and the heading of each side, in the
    start pose's parent frame; headings wrapped."""
    x, y, yaw = start_pose
    corners, headings = [(x, y)], []
    for k in range(sides):
        heading = wrap_angle(yaw + turn_sign * k * 0.5 * math.pi)
        headings.append(heading)
        x, y = x + side_m * math.cos(heading), y + side_m * math.sin(heading)
        corners.append((x, y))
    return corners, headings


class SquareSequencer(object):
    """The five-state machine. reset() forgets the plan; the next step() plans from its pose."""

    def __init__(self, config=None):
        self.config = config or SquareConfig()
        c = self.config
        if c.turn not in TURN_SIGN:
            raise ValueError('turn %r: must be one of %s' % (c.turn, ', '.join(TURN_SIGN)))
        if c.sides < 1 or c.side_m <= 0.0:
            raise ValueError('need at least one side of positive length (sides=%r, side_m=%r)'
                             % (c.sides, c.side_m))
        self.turn_sign = TURN_SIGN[c.turn]
        self.reset()

    def reset(self):
        self.state = CALC_FORWARD
        self.side = 0               # the side being driven, or just driven and now turned from
                                    # (-1: the turn to the first side, when it is turned)
        self.corners = None         # planned corners in odom, after the first step
        self.headings = None
        self.offset_rad = 0.0       # the first side's heading from the start's
        self.target = None          # Target, set by the CALC states

    def plan(self, pose, heading_offset_rad=0.0):
        """Plan from pose (x, y, yaw) with the first side heading heading_offset_rad from
        the robot's heading (control.square_fit): the robot turns to it first, drives the
        polygon, and its last turn brings it back to the heading it started with (where the
        person it followed was). step() plans with no offset when plan() is not called
        after reset(). A non-finite pose or offset plans nothing."""
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        offset = float(heading_offset_rad)
        if not all(math.isfinite(v) for v in (x, y, yaw, offset)):
            return
        yaw = wrap_angle(yaw)
        self.offset_rad = wrap_angle(offset)
        self.corners, self.headings = plan_polygon((x, y, yaw + self.offset_rad),
                                                   self.config.side_m, self.config.sides,
                                                   self.turn_sign)
        if self.offset_rad != 0.0:
            self.side = -1
            self.target = Target('heading', x, y, self.headings[0])
            self.state = MOVE_TURN
        else:
            self.side, self.target, self.state = 0, None, CALC_FORWARD

    @property
    def done(self):
        return self.state == STOP

    def step(self, pose):
        """One control step at the given odometry pose (x, y, yaw).

        Returns (state, linear_mps, angular_radps); state is the state after this step.
        A non-finite pose gives a stop and changes nothing.
        A CALC state passes straight on to its MOVE state within the same step.
        """
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(yaw)):
            return self.state, 0.0, 0.0     # a pose that is no pose: stop, plan unchanged
        yaw = wrap_angle(yaw)
        if self.corners is None:
            self.plan((x, y, yaw))
        if self.state == CALC_FORWARD:
            ex, ey = self.corners[self.side + 1]
            self.target = Target('point', ex, ey, self.headings[self.side])
            self.state = MOVE_FORWARD
        if self.state == MOVE_FORWARD:
            command = self._drive(x, y, yaw)
            if command is not None:
                return (self.state,) + command
            self.state = CALC_TURN
        if self.state == CALC_TURN:
            next_heading = wrap_angle(self.headings[self.side] + self.turn_sign * 0.5 * math.pi)
            if self.side == self.config.sides - 1:
                next_heading = wrap_angle(next_heading - self.offset_rad)   # the start's
            cx, cy = self.corners[self.side + 1]
            self.target = Target('heading', cx, cy, next_heading)
            self.state = MOVE_TURN
        if self.state == MOVE_TURN:
            command = self._turn(yaw)
            if command is not None:
                return (self.state,) + command
            self.side += 1
            self.state = STOP if self.side >= self.config.sides else CALC_FORWARD
            if self.state == CALC_FORWARD:
                return self.step((x, y, yaw))
        return STOP, 0.0, 0.0

    def _drive(self, x, y, yaw):
        """(linear, angular) toward the target point along the side's line, or None when there."""
        c, t = self.config, self.target
        ux, uy = math.cos(t.yaw), math.sin(t.yaw)
        dx, dy = t.x - x, t.y - y
        along = dx * ux + dy * uy               # distance left along the side
        if along <= c.position_tolerance_m:
            return None
        cross = dx * -uy + dy * ux              # > 0: the line lies to the robot's left
        desired = wrap_angle(t.yaw + math.atan(c.cross_track_gain * cross))
        heading_error = angle_diff(desired, yaw)
        angular = clamp(c.heading_gain * heading_error, -c.max_hold_radps, c.max_hold_radps)
        speed = approach_speed(along, c.linear_mps, c.min_linear_mps, c.linear_gain,
                               c.linear_decel_mps2)
        return speed * max(math.cos(heading_error), 0.0), angular

    def _turn(self, yaw):
        """(0, angular) toward the target heading, or None when within tolerance."""
        c = self.config
        error = angle_diff(self.target.yaw, yaw)
        if abs(error) <= c.angle_tolerance_rad:
            return None
        rate = approach_speed(abs(error), c.angular_radps, c.min_angular_radps, c.angular_gain,
                              c.angular_decel_radps2)
        return 0.0, math.copysign(rate, error)
