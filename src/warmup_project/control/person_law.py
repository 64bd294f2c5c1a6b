"""Person following: proportional control of distance and bearing, with a speed feed-forward.

Pure Python, no rospy. Frame base_link (x forward, y left); metres, radians, m/s, rad/s.

For a person at range r and bearing b, walking at u m/s along the robot's heading:

    w = k_bearing * b
    v = (feedforward * u + k_distance * (r - follow_m)) * max(0, cos b)

The original's law is the same without the feed-forward (feedforward = 0). A proportional law
alone lags a walking person by u / k_distance (0.25 / 1.2 = 0.2 m); the feed-forward takes
that lag away. cos b slows the robot while the person is off to the side, so that it turns
first. Backing off (from a person who comes nearer, or walks at the robot) is limited by
the free space behind the body, which the 360-degree laser sees but no bumper feels: at
most max_reverse_mps, and at most (rear clearance - rear_margin_m) / REAR_STOP_S, so that
the robot slows as it nears whatever is behind it and stops rear_margin_m short of it.
"""
import math

from warmup_project.geometry import clamp

DEFAULT_FOLLOW_M = 0.8
MIN_FOLLOW_M = 0.3          # the laser sees nothing under 0.2 m: never follow closer than this
DEFAULT_K_DISTANCE = 1.2    # m/s per m of distance error
DEFAULT_K_BEARING = 2.0     # rad/s per rad of bearing
DEFAULT_FEEDFORWARD = 1.0   # fraction of the person's forward speed added to v
DEFAULT_MAX_LINEAR_MPS = 0.3
DEFAULT_MAX_ANGULAR_RADPS = 2.0
DEFAULT_MAX_REVERSE_MPS = 0.3  # as fast as forward: a person walking at the robot at 0.28 m/s
                               # reached it when it backed off at 0.1 m/s
DEFAULT_REAR_MARGIN_M = 0.15   # no reversing with anything this close behind the body
REAR_STOP_S = 1.0              # backing off at most (rear clearance - margin) / this


class PersonLaw(object):
    """(range, bearing, person's forward speed, clearance behind) -> (linear_mps, angular_radps)."""

    def __init__(self, follow_m=DEFAULT_FOLLOW_M, k_distance=DEFAULT_K_DISTANCE,
                 k_bearing=DEFAULT_K_BEARING, feedforward=DEFAULT_FEEDFORWARD,
                 max_linear_mps=DEFAULT_MAX_LINEAR_MPS,
                 max_angular_radps=DEFAULT_MAX_ANGULAR_RADPS,
                 max_reverse_mps=DEFAULT_MAX_REVERSE_MPS, rear_margin_m=DEFAULT_REAR_MARGIN_M):
        if follow_m < MIN_FOLLOW_M:
            raise ValueError('follow_m = %r: the laser sees nothing under 0.2 m; follow at '
                             '%g m or more' % (follow_m, MIN_FOLLOW_M))
        self.follow_m = follow_m
        self.k_distance, self.k_bearing, self.feedforward = k_distance, k_bearing, feedforward
        self.max_linear_mps, self.max_angular_radps = max_linear_mps, max_angular_radps
        self.max_reverse_mps, self.rear_margin_m = max_reverse_mps, rear_margin_m

    def compute(self, range_m, bearing_rad, person_forward_mps=0.0,
                rear_clearance_m=float('inf')):
        """The command for a person at (range_m, bearing_rad) in base_link.

        person_forward_mps: the person's speed over the ground along the robot's heading
        (negative: coming towards the robot); rear_clearance_m: free space behind the body.
        Non-finite input gives a stop.
        """
        if not all(math.isfinite(x) for x in (range_m, bearing_rad, person_forward_mps)):
            return 0.0, 0.0
        w = clamp(self.k_bearing * bearing_rad, -self.max_angular_radps, self.max_angular_radps)
        error = range_m - self.follow_m
        v = (self.feedforward * person_forward_mps + self.k_distance * error) \
            * max(0.0, math.cos(bearing_rad))
        reverse = clamp((rear_clearance_m - self.rear_margin_m) / REAR_STOP_S, 0.0,
                        self.max_reverse_mps) if not math.isnan(rear_clearance_m) else 0.0
        v = clamp(v, -reverse, self.max_linear_mps)
        return v, w
