"""The simulated Neato's body: differential-drive kinematics, contact, bump switches, odometry.

The robot is a disc of neato.ROBOT_RADIUS_M on two wheels neato.WHEEL_BASE_M
apart. Wheel speeds come in already through the driver's arithmetic
(neato.wheel_speeds), ramp toward their target at WHEEL_ACCEL_MPS2 and move the
body along an exact arc. The body never passes through a wall, an obstacle or
a leg: a step that would push into one is cut short where the body touches
(rotation on the spot is always allowed, the body being round), and the bump
switches close while the body touches something:

    bearing of the touch point from the heading   switch
    within +-FRONT_BOTH_HALF_ANGLE_RAD             both front switches
    up to +-FRONT_HALF_ANGLE_RAD                   leftFront (left, +) / rightFront (right, -)
    up to +-SIDE_HALF_ANGLE_RAD                    leftSide / rightSide
    further back                                   none (the Neato has no rear bumper)

Odometry integrates the wheel encoders; with noise each wheel's distance has a
fixed scale error per run and a random walk, both drawn from a numpy Generator,
so a seed gives the same run. Blocked wheels stall (encoders follow the true
motion), so odometry does not run away while the robot is pinned.

No rospy here. Units: m, s, rad; the pose is in the world frame.
"""
import math

import numpy as np

from warmup_project.geometry import Pose2D, wrap_angle
from warmup_project.neato import (Bump, NO_BUMP, ROBOT_RADIUS_M, WHEEL_BASE_M, HALF_WHEEL_BASE_M,
                                  body_twist)

WHEEL_ACCEL_MPS2 = 2.0          # a wheel reaches 0.3 m/s in 0.15 s
CONTACT_TOLERANCE_M = 0.005     # a gap below this counts as touching
BISECTION_STEPS = 12            # cuts a blocked step to 1/4096 of its length
FRONT_BOTH_HALF_ANGLE_RAD = math.radians(10.0)
FRONT_HALF_ANGLE_RAD = math.radians(45.0)
SIDE_HALF_ANGLE_RAD = math.radians(135.0)
GRAVITY_MPS2 = 9.80665
STRAIGHT_EPS_RADPS = 1e-9       # below this the arc is a straight line
# Odometry error with noise on. "The pose is good" on the real robot (NEATO.md):
ODOM_SCALE_SIGMA = 0.005        # both wheels' common distance scale error for a run, fraction
# each wheel's own scale error on top (a difference between the wheels turns odometry's heading:
# 0.0005 gives about 0.2 deg of heading drift per metre, a Neato whose "path lengths agree with
# the commands" and whose squares close by odometry within centimetres)
ODOM_WHEEL_SCALE_SIGMA = 0.0005
ODOM_WALK_SIGMA_M = 0.001       # random walk of a wheel's distance, m per sqrt(m) travelled
ACCEL_NOISE_SIGMA_G = 0.005     # accelerometer noise, g


class Robot(object):
    """The true state of the simulated robot and its odometry.

    Read after step(): pose (Pose2D, world), twist_mps_radps (true v, w in base_link),
    odom_pose (Pose2D, odom frame), odom_twist_mps_radps, encoders_m (left, right),
    bump (neato.Bump), accel_g (x, y, z), blocked (the last step was cut short).
    """

    def __init__(self, world, rng=None, noise=True, radius_m=ROBOT_RADIUS_M,
                 wheel_accel_mps2=WHEEL_ACCEL_MPS2):
        self.world = world
        self.rng = rng if rng is not None else np.random.default_rng()
        self.noise = bool(noise)
        self.radius_m = radius_m
        self.wheel_accel_mps2 = wheel_accel_mps2
        self.reset()

    # --- commands and resets -------------------------------------------------------------

    def reset(self, pose=None):
        """Back to the world's start (or pose), at rest, odometry and encoders at zero."""
        self.pose = Pose2D(*(pose if pose is not None else self.world.robot_start))
        self.target_wheels_mps = (0.0, 0.0)
        self.wheels_mps = (0.0, 0.0)
        self.twist_mps_radps = (0.0, 0.0)
        self.accel_g = (0.0, 0.0, 1.0)
        self.blocked = False
        self.bump = NO_BUMP
        self.contacts = []
        self.time_s = 0.0
        self._pressed_until_s = -math.inf
        self._static_ref = None     # (x, y, gap) of the last exact clearance; None forces one
        if self.noise:
            self._odom_scale = (1.0 + self.rng.normal(0.0, ODOM_SCALE_SIGMA)
                                + self.rng.normal(0.0, ODOM_WHEEL_SCALE_SIGMA, size=2))
        else:
            self._odom_scale = np.ones(2)
        self.reset_odom()

    def reset_odom(self):
        """Odometry pose and encoders back to zero (the driver's reset_odom)."""
        self.odom_pose = Pose2D(0.0, 0.0, 0.0)
        self.odom_twist_mps_radps = (0.0, 0.0)
        self.encoders_m = (0.0, 0.0)

    def command_wheels(self, left_mps, right_mps):
        """The wheel speeds to reach (after the driver's arithmetic); non-finite -> stop."""
        if not (math.isfinite(left_mps) and math.isfinite(right_mps)):
            left_mps = right_mps = 0.0
        self.target_wheels_mps = (float(left_mps), float(right_mps))

    def press_front(self, duration_s):
        """Close both front switches for duration_s, as a hand tapping the bumper."""
        self._pressed_until_s = self.time_s + duration_s

    # --- one step ------------------------------------------------------------------------

    def step(self, dt_s, legs=None):
        """Advance dt_s seconds. legs: optional (J, 3) x, y, r of moving circles."""
        self.time_s += dt_s
        v_before = self.twist_mps_radps[0]
        left, right = (_ramp(w, t, self.wheel_accel_mps2 * dt_s)
                       for w, t in zip(self.wheels_mps, self.target_wheels_mps))
        v, w = body_twist(left, right)
        old = self.pose
        new = _arc(old, v, w, dt_s)
        fraction = 1.0
        if v != 0.0:
            fraction = self._free_fraction(old, new, legs)
        self.blocked = fraction < 1.0
        if self.blocked:
            new = Pose2D(old.x + fraction * (new.x - old.x), old.y + fraction * (new.y - old.y),
                         new.yaw)
            v *= fraction
            left, right = v - w * HALF_WHEEL_BASE_M, v + w * HALF_WHEEL_BASE_M   # stalled
        self.pose = new
        self.wheels_mps = (left, right)
        self.twist_mps_radps = (v, w)
        self._update_odometry(left * dt_s, right * dt_s, dt_s)
        self._update_accel(v_before, v, w, dt_s)
        self._update_bump(legs)

    def _free_fraction(self, old, new, legs):
        """The largest part of the step old -> new that keeps the body out of everything."""
        if self._static_gap_lower_bound(new.x, new.y) >= 0.0 and _legs_gap(new.x, new.y, legs,
                                                                          self.radius_m) >= 0.0:
            return 1.0        # far from every wall and leg: no exact check needed
        gap_new = self._clearance(new.x, new.y, legs)
        if gap_new >= 0.0 or gap_new >= self._clearance(old.x, old.y, legs):
            return 1.0        # free, or moving out of a (numerically) touching contact
        low, high = 0.0, 1.0
        for _ in range(BISECTION_STEPS):
            mid = 0.5 * (low + high)
            if self._clearance(old.x + mid * (new.x - old.x), old.y + mid * (new.y - old.y),
                               legs) >= 0.0:
                low = mid
            else:
                high = mid
        return low

    def _static_gap_lower_bound(self, x, y):
        """A cheap lower bound of the gap to the walls and obstacles at (x, y).

        The exact gap was computed at a reference point; the body cannot have come nearer
        to anything than that gap minus the distance moved since (triangle inequality).
        """
        if self._static_ref is None:
            return -math.inf
        rx, ry, gap = self._static_ref
        return gap - math.hypot(x - rx, y - ry)

    def _clearance(self, x, y, legs):
        """Gap (m) between the body at (x, y) and the nearest thing; negative = overlap."""
        static = self.world.distance_to_nearest(x, y) - self.radius_m
        self._static_ref = (x, y, static)
        return min(static, _legs_gap(x, y, legs, self.radius_m))

    # --- sensors -------------------------------------------------------------------------

    def _update_odometry(self, dl_m, dr_m, dt_s):
        if self.noise and (dl_m or dr_m):
            walk = self.rng.normal(0.0, ODOM_WALK_SIGMA_M, size=2)
            dl_m = dl_m * self._odom_scale[0] + walk[0] * math.sqrt(abs(dl_m))
            dr_m = dr_m * self._odom_scale[1] + walk[1] * math.sqrt(abs(dr_m))
        ds, dth = 0.5 * (dl_m + dr_m), (dr_m - dl_m) / WHEEL_BASE_M
        o = self.odom_pose
        mid = o.yaw + 0.5 * dth
        self.odom_pose = Pose2D(o.x + ds * math.cos(mid), o.y + ds * math.sin(mid),
                                wrap_angle(o.yaw + dth))
        self.odom_twist_mps_radps = (ds / dt_s, dth / dt_s) if dt_s > 0 else (0.0, 0.0)
        self.encoders_m = (self.encoders_m[0] + dl_m, self.encoders_m[1] + dr_m)

    def _update_accel(self, v_before, v, w, dt_s):
        ax = (v - v_before) / dt_s if dt_s > 0 else 0.0
        ay = v * w      # centripetal
        accel = np.array([ax / GRAVITY_MPS2, ay / GRAVITY_MPS2, 1.0])
        if self.noise:
            accel += self.rng.normal(0.0, ACCEL_NOISE_SIGMA_G, size=3)
        self.accel_g = tuple(float(a) for a in accel)

    def _update_bump(self, legs):
        """Close the switches on the sides where the body touches something."""
        x, y, yaw = self.pose
        bearings = []
        if self._static_gap_lower_bound(x, y) <= CONTACT_TOLERANCE_M:
            dist, points = self.world.closest_points(x, y)
            touching = dist - self.radius_m <= CONTACT_TOLERANCE_M
            bearings += [math.atan2(py - y, px - x) - yaw for px, py in points[touching]]
            gap = float(dist.min()) - self.radius_m if len(dist) else math.inf
            self._static_ref = (x, y, gap)
        if legs is not None:
            for lx, ly, lr in legs:
                if math.hypot(lx - x, ly - y) - lr - self.radius_m <= CONTACT_TOLERANCE_M:
                    bearings.append(math.atan2(ly - y, lx - x) - yaw)
        self.contacts = [wrap_angle(b) for b in bearings]
        switches = [False, False, False, False]
        for b in self.contacts:
            for i, closed in enumerate(switches_for_bearing(b)):
                switches[i] = switches[i] or closed
        if self.time_s < self._pressed_until_s:
            switches[0] = switches[2] = True
        self.bump = Bump(*switches)


def switches_for_bearing(bearing_rad):
    """Bump (leftFront, leftSide, rightFront, rightSide) closed by a touch at this bearing.

    bearing_rad: direction of the touch point from the robot's centre, relative to its
    heading, counter-clockwise positive (left).
    """
    b = wrap_angle(bearing_rad)
    a = abs(b)
    left = b >= 0.0
    if a <= FRONT_BOTH_HALF_ANGLE_RAD:
        return Bump(True, False, True, False)
    if a <= FRONT_HALF_ANGLE_RAD:
        return Bump(left, False, not left, False)
    if a <= SIDE_HALF_ANGLE_RAD:
        return Bump(False, left, False, not left)
    return NO_BUMP


def _legs_gap(x, y, legs, radius_m):
    """Gap (m) between a disc of radius_m at (x, y) and the nearest leg; inf without legs."""
    gap = math.inf
    if legs is not None:
        for lx, ly, lr in legs:
            gap = min(gap, math.hypot(lx - x, ly - y) - lr - radius_m)
    return gap


def _ramp(current, target, max_change):
    """current moved toward target by at most max_change."""
    return current + max(-max_change, min(max_change, target - current))


def _arc(pose, v_mps, w_radps, dt_s):
    """The pose after driving at (v, w) for dt_s along an exact arc."""
    x, y, yaw = pose
    if abs(w_radps) < STRAIGHT_EPS_RADPS:
        return Pose2D(x + v_mps * dt_s * math.cos(yaw), y + v_mps * dt_s * math.sin(yaw), yaw)
    new_yaw = yaw + w_radps * dt_s
    radius = v_mps / w_radps
    return Pose2D(x + radius * (math.sin(new_yaw) - math.sin(yaw)),
                  y - radius * (math.cos(new_yaw) - math.cos(yaw)), wrap_angle(new_yaw))
