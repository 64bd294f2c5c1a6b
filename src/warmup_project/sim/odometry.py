"""The simulated Neato's odometry: what its encoders count, with noise, integrated into a pose.

The robot (robot.py) gives the distance each wheel rolled in a step. Without noise the
encoders count it exactly; with noise each wheel's distance has a fixed scale error per
run and a random walk, both drawn from a numpy Generator, so a seed gives the same run.
The walk is a function of the distance each wheel has rolled (DistanceWalk), not of the
ticks: when the robot starts or stops a tick later, as it does through a transport, it
meets the same odometry error along the same path (so a run through ROS and the same run
in lockstep agree). integrate() turns the two wheels' distances into the odometry pose
(the mid-heading arc of the differential drive).

No rospy here. Units: m, s, rad.
"""
import math

import numpy as np

from warmup_project.geometry import Pose2D, wrap_angle
from warmup_project.neato import WHEEL_BASE_M

# Odometry error with noise on. "The pose is good" on the real robot (NEATO.md):
ODOM_SCALE_SIGMA = 0.005        # both wheels' common distance scale error for a run, fraction
# each wheel's own scale error on top (a difference between the wheels turns odometry's heading:
# 0.0005 gives about 0.2 deg of heading drift per metre, a Neato whose "path lengths agree with
# the commands" and whose squares close by odometry within centimetres)
ODOM_WHEEL_SCALE_SIGMA = 0.0005
ODOM_WALK_SIGMA_M = 0.001       # random walk of a wheel's distance, m per sqrt(m) travelled
ODOM_WALK_STEP_M = 0.01         # ...drawn once per this much rolled, linear in between
WALK_SEED_BITS = 63             # each wheel's walk has its own stream, seeded from the robot's
WALK_DRAWS = 256                # ...drawn this many knots at a time (the same values as one by one)
WHEELS = 2                      # left, right


class DistanceWalk(object):
    """A random walk in distance rolled: W(0) = 0, W(s + step) - W(s) ~ N(0, sigma^2 step),
    linear between the knots. advance(d) rolls |d| further and returns the change of W."""

    def __init__(self, rng, sigma_m_per_sqrt_m, step_m=ODOM_WALK_STEP_M):
        self.rng = rng
        self.knot_sigma_m = sigma_m_per_sqrt_m * math.sqrt(step_m)
        self.step_m = step_m
        self._draws, self._next_draw = [], 0
        self.rolled_m = 0.0
        self.knot = 0                   # index of the knot at or before rolled_m
        self.w_knot = 0.0               # W there...
        self.w_next = self._draw(0.0)   # ...and at the next knot
        self.w = 0.0                    # W at rolled_m

    def _draw(self, w):
        if self._next_draw >= len(self._draws):
            self._draws = self.rng.normal(0.0, self.knot_sigma_m, size=WALK_DRAWS).tolist()
            self._next_draw = 0
        self._next_draw += 1
        return w + self._draws[self._next_draw - 1]

    def advance(self, d_m):
        self.rolled_m += abs(d_m)
        while self.rolled_m >= (self.knot + 1) * self.step_m:
            self.knot += 1
            self.w_knot, self.w_next = self.w_next, self._draw(self.w_next)
        frac = self.rolled_m / self.step_m - self.knot
        w = self.w_knot + frac * (self.w_next - self.w_knot)
        change, self.w = w - self.w, w
        return change


class EncoderErrors(object):
    """One run's encoder errors: each wheel's scale error and DistanceWalk, drawn from rng
    (with noise; without, the encoders are exact and nothing is drawn)."""

    def __init__(self, rng, noise=True):
        if noise:
            self.scale = (1.0 + rng.normal(0.0, ODOM_SCALE_SIGMA)
                          + rng.normal(0.0, ODOM_WHEEL_SCALE_SIGMA, size=WHEELS))
            self.walks = [DistanceWalk(np.random.default_rng(seed), ODOM_WALK_SIGMA_M)
                          for seed in rng.integers(0, 2 ** WALK_SEED_BITS, size=WHEELS)]
        else:
            self.scale = np.ones(WHEELS)
            self.walks = None

    def counted(self, dl_m, dr_m):
        """The distances (left, right) the encoders count for the wheels' true dl_m, dr_m."""
        if self.walks is not None and (dl_m or dr_m):
            dl_m = dl_m * self.scale[0] + self.walks[0].advance(dl_m)
            dr_m = dr_m * self.scale[1] + self.walks[1].advance(dr_m)
        return dl_m, dr_m


def integrate(pose, dl_m, dr_m):
    """The odometry pose after the wheels counted dl_m, dr_m from pose, and the step's
    (distance_m, turn_rad) along the mid heading."""
    ds, dth = 0.5 * (dl_m + dr_m), (dr_m - dl_m) / WHEEL_BASE_M
    mid = pose.yaw + 0.5 * dth
    return (Pose2D(pose.x + ds * math.cos(mid), pose.y + ds * math.sin(mid),
                   wrap_angle(pose.yaw + dth)), ds, dth)
