"""From a force in the robot's frame to (linear m/s, angular rad/s).

Pure: no rospy. `FieldLaw.compute` turns toward the force's direction (proportional on the
bearing), drives forward at cruise speed scaled by how well the robot already points along the
force (cos of the bearing, zero beyond turn_in_place_rad so it turns on the spot), by the
clearance ahead (slow near obstacles) and by the distance to the goal (slow on approach).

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
