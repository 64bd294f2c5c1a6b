"""From a force in the robot's frame to (linear m/s, angular rad/s), and the bump reaction.

Pure: no rospy. `FieldLaw.compute` turns toward the force's direction (proportional on the
bearing), drives forward at cruise speed scaled by how well the robot already points along the
force (cos of the bearing, zero beyond turn_in_place_rad so it turns on the spot), by the
clearance ahead (slow near obstacles) and by the distance to the goal (slow on approach).

`BumpReaction` is the reflex for the bump switches: back off for backoff_s, then turn away from
the pressed side for turn_s. It is a small state machine on the time the caller passes in.
Switches that still read pressed stuck_s after the first press, through the reflex's back-offs
and turns, are taken as stuck (a real Neato's switch stayed pressed for 10 s in one recording):
the reflex then ignores them, instead of backing off and turning on and on, until the caller
reports them released, and the robot goes on by its laser. (A real contact that two
reflexes did not free is left to the potential field, which pushes away from what the laser
sees; cmd_guard still refuses forward motion while a front switch reads pressed.)
"""
import math

from warmup_project.geometry import clamp

# --- defaults (the controller exposes each as a ~param) -------------------------------------
CRUISE_MPS = 0.25              # forward speed with the way clear
TURN_GAIN = 2.0                # angular speed per radian of bearing to the force, 1/s
MAX_TURN_RADPS = 1.5           # turn rate limit of this law
TURN_IN_PLACE_RAD = math.pi / 2.0   # beyond this bearing the robot only turns
SLOW_CLEARANCE_M = 0.45        # the body's clearance ahead below which the robot slows
STOP_CLEARANCE_M = 0.08        # ... reaching min_speed_fraction at this clearance
MIN_SPEED_FRACTION = 0.25      # the slowest fraction of cruise kept near obstacles and the goal
APPROACH_M = 0.5               # slow down inside this distance to the goal
MIN_FORCE = 1e-6               # a force weaker than this gives no direction: stop

BACKOFF_S = 0.6                # bump reaction: how long to back off
BACKOFF_MPS = 0.15             # ... at this speed
BUMP_TURN_S = 0.8              # then how long to turn away
BUMP_TURN_RADPS = 1.5          # ... at this rate
BUMP_STUCK_S = 3.0             # pressed this long through two reactions: a stuck switch


class FieldLaw(object):
    """compute(force_xy, clearance_m, goal_distance_m) -> (linear_mps, angular_radps)."""

    def __init__(self, cruise_mps=CRUISE_MPS, turn_gain=TURN_GAIN, max_turn_radps=MAX_TURN_RADPS,
                 turn_in_place_rad=TURN_IN_PLACE_RAD, slow_clearance_m=SLOW_CLEARANCE_M,
                 stop_clearance_m=STOP_CLEARANCE_M, min_speed_fraction=MIN_SPEED_FRACTION,
                 approach_m=APPROACH_M):
        if slow_clearance_m <= stop_clearance_m:
            raise ValueError('slow_clearance_m (%r) must exceed stop_clearance_m (%r)'
                             % (slow_clearance_m, stop_clearance_m))
        self.cruise_mps = cruise_mps
        self.turn_gain = turn_gain
        self.max_turn_radps = max_turn_radps
        self.turn_in_place_rad = turn_in_place_rad
        self.slow_clearance_m = slow_clearance_m
        self.stop_clearance_m = stop_clearance_m
        self.min_speed_fraction = min_speed_fraction
        self.approach_m = approach_m

    def clearance_scale(self, clearance_m):
        """1 with room ahead, falling linearly to min_speed_fraction at stop_clearance_m."""
        if not math.isfinite(clearance_m):
            return 1.0
        frac = (clearance_m - self.stop_clearance_m) / (self.slow_clearance_m -
                                                        self.stop_clearance_m)
        return clamp(frac, self.min_speed_fraction, 1.0)

    def approach_scale(self, goal_distance_m):
        """1 far from the goal, proportional to the distance inside approach_m (floored)."""
        if self.approach_m <= 0.0 or not math.isfinite(goal_distance_m):
            return 1.0
        return clamp(goal_distance_m / self.approach_m, self.min_speed_fraction, 1.0)

    def compute(self, force_xy, clearance_m=math.inf, goal_distance_m=math.inf):
        fx, fy = float(force_xy[0]), float(force_xy[1])
        if not (math.isfinite(fx) and math.isfinite(fy)) or math.hypot(fx, fy) < MIN_FORCE:
            return 0.0, 0.0
        bearing = math.atan2(fy, fx)
        w = clamp(self.turn_gain * bearing, -self.max_turn_radps, self.max_turn_radps)
        if abs(bearing) >= self.turn_in_place_rad:
            return 0.0, w
        v = self.cruise_mps * math.cos(bearing) * self.clearance_scale(clearance_m) \
            * self.approach_scale(goal_distance_m)
        return v, w


class BumpReaction(object):
    """Back off, then turn away from the pressed side; command(now_s) -> (v, w) or None."""

    BACKOFF, TURN = 'backoff', 'turn'

    def __init__(self, backoff_s=BACKOFF_S, backoff_mps=BACKOFF_MPS, turn_s=BUMP_TURN_S,
                 turn_radps=BUMP_TURN_RADPS, stuck_s=BUMP_STUCK_S):
        self.backoff_s = backoff_s
        self.backoff_mps = backoff_mps
        self.turn_s = turn_s
        self.turn_radps = turn_radps
        self.stuck_s = stuck_s
        self.reset()

    def reset(self):
        self.start_s = None
        self.turn_sign = 0
        self.count = 0
        self.pressed_since_s = None   # the first press not followed by a release

    def release(self):
        """The switches read released: a new press is a new contact."""
        self.pressed_since_s = None

    def stuck(self, now_s):
        """True when the switches have read pressed for stuck_s without a release."""
        return self.pressed_since_s is not None and self.stuck_s > 0.0 and \
            now_s - self.pressed_since_s >= self.stuck_s

    @staticmethod
    def turn_away(bump, free_side=1):
        """+1 (left) or -1 (right): away from the pressed side; free_side when both or neither."""
        left = bool(bump.left_front or bump.left_side)
        right = bool(bump.right_front or bump.right_side)
        if left and not right:
            return -1
        if right and not left:
            return 1
        return 1 if free_side >= 0 else -1

    def phase(self, now_s):
        """BACKOFF, TURN or None (idle) at now_s."""
        if self.start_s is None:
            return None
        t = now_s - self.start_s
        if t < 0.0 or t >= self.backoff_s + self.turn_s:
            return None
        return self.BACKOFF if t < self.backoff_s else self.TURN

    def trigger(self, now_s, bump, free_side=1):
        """Start (or restart) the reaction for a pressed bump; ignored while already backing off."""
        if self.pressed_since_s is None or now_s < self.pressed_since_s:
            self.pressed_since_s = now_s
        if self.phase(now_s) == self.BACKOFF or self.stuck(now_s):
            return
        self.start_s = now_s
        self.turn_sign = self.turn_away(bump, free_side)
        self.count += 1

    def command(self, now_s):
        """(v, w) while reacting; None when idle, or when the switches are stuck."""
        if self.stuck(now_s):
            self.start_s = None
            return None
        p = self.phase(now_s)
        if p is None:
            self.start_s = None
            return None
        if p == self.BACKOFF:
            return -self.backoff_mps, 0.0
        return 0.0, self.turn_sign * self.turn_radps
