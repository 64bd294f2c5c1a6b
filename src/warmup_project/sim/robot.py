"""The simulated Neato's body: differential-drive kinematics, contact, bump switches, odometry.

The robot is a disc of neato.ROBOT_RADIUS_M on two wheels neato.WHEEL_BASE_M
apart. Wheel speeds come in already through the driver's arithmetic
(neato.wheel_speeds); the motors ramp toward them at WHEEL_ACCEL_MPS2, whatever
the body does, and the body follows an exact arc while it is free.

Contact. The body never passes through a wall, an obstacle or a leg. Each step
the body's translation (the chord of the commanded arc) is checked against
everything it touches; against each contact normal n (from the touch point to
the centre):
  - the part of the translation into the surface (d . n < 0) is stopped;
  - the part along the surface goes through, less Coulomb friction: its length
    is cut by CONTACT_FRICTION times the length of the part pushed into the
    surface (so a body meeting a wall at less than atan(1 / CONTACT_FRICTION),
    about 73 degrees, from head on slides along it, and a steeper one stalls);
  - the part away from the surface goes through;
  - the rotation always goes through: the body is round, turning it moves no
    point of it into anything.
So, as its two wheels and the normal dictate, a robot against something pivots
(turns in place, then drives off once its heading points away), slides along it
(scraping at an angle), or stalls (pushing straight in). A step that would still
overlap something is cut short where the body touches (bisection) and the rest
of the step slides along what it met, up to CONTACT_PASSES times a step.

The bump switches close while the body touches something (within
CONTACT_TOLERANCE_M):

    bearing of the touch point from the heading   switch
    within +-FRONT_BOTH_HALF_ANGLE_RAD             both front switches
    up to +-FRONT_HALF_ANGLE_RAD                   leftFront (left, +) / rightFront (right, -)
    up to +-SIDE_HALF_ANGLE_RAD                    leftSide / rightSide
    further back                                   none (the Neato has no rear bumper)

with bump_model='gazebo' (the course's Gazebo Neato) any contact, rear included,
closes all four. Ground truth of contact covers the whole body: `contacts` holds
the bearing of every touch point (rear ones too) and `contact_points` the
Contact(bearing_rad, x, y) of each, the point in the world frame;
contact_sectors() says which of CONTACT_SECTORS they fall in.

Wheels and odometry. The wheels roll on the floor without slipping along their
own direction; against something the motors keep their speed and the tyres
slip (or the motors stall), and the lateral scrape along a wall skids the
wheels sideways. The encoders count what the wheels roll: the body's true
displacement along its heading, -+ the true rotation times half the wheel
base. So a pinned robot's odometry stands still, a turning one turns, and a
robot scraping along a wall at an angle sees in its odometry only the part of
the slide along its heading (the lateral skid is invisible to it, as on a real
robot). Odometry integrates the encoders; with noise each wheel's distance has
a fixed scale error per run and a random walk in the distance rolled
(sim/odometry.py), drawn from the robot's numpy Generator, so a seed gives the same run.

No rospy here. Units: m, s, rad; the pose is in the world frame.
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import Pose2D, wrap_angle
from warmup_project.neato import Bump, NO_BUMP, ROBOT_RADIUS_M, HALF_WHEEL_BASE_M, body_twist
from warmup_project.sim import odometry

WHEEL_ACCEL_MPS2 = 2.0          # a wheel reaches 0.3 m/s in 0.15 s
CONTACT_TOLERANCE_M = 0.005     # a gap below this counts as touching
BISECTION_STEPS = 12            # cuts a blocked step to 1/4096 of its length
# A surface this near the body constrains its motion (bisection leaves the body within a
# micrometre of what it hit; this is well below the switches' CONTACT_TOLERANCE_M)
CONSTRAINT_GAP_M = 1e-4
# Numerical slack: a step may end this far inside a surface it slides along (round-off)
OVERLAP_SLACK_M = 1e-9
CONTACT_FRICTION = 0.3          # Coulomb friction of the bumper's plastic on a wall or a leg
CONTACT_PASSES = 3              # cut-and-slide passes in one step (a corner needs two)
FRONT_BOTH_HALF_ANGLE_RAD = math.radians(10.0)
FRONT_HALF_ANGLE_RAD = math.radians(45.0)
SIDE_HALF_ANGLE_RAD = math.radians(135.0)
GRAVITY_MPS2 = 9.80665
STRAIGHT_EPS_RADPS = 1e-9       # below this the arc is a straight line
ACCEL_NOISE_SIGMA_G = 0.005     # accelerometer noise, g
BUMP_MODELS = ('neato', 'gazebo')   # switches by bearing / any contact closes all four
ALL_PRESSED = Bump(True, True, True, True)
# Where on the body a contact is: the bumper's four switch sectors, and the rear (no switch)
CONTACT_SECTORS = ('leftFront', 'leftSide', 'rightFront', 'rightSide', 'rear')


Contact = namedtuple('Contact', 'bearing_rad x y')
Contact.__doc__ = """A touch: bearing of the touch point from the robot's heading (rad, + left),
and the point in the world frame (m)."""


class Robot(object):
    """The true state of the simulated robot and its odometry.

    Read after step(): pose (Pose2D, world), twist_mps_radps (true v along the heading, w),
    odom_pose (Pose2D, odom frame), odom_twist_mps_radps, encoders_m (left, right),
    wheels_mps (what the wheels roll), drive_mps (the motors' speeds), bump (neato.Bump),
    accel_g (x, y, z: the true acceleration; accel_reading() is what the accelerometer reads,
    with its noise, drawn per reading), blocked (a contact stopped or slowed part of the last
    step),
    contacts (bearings of every touch, rear included), contact_points (Contact of each).

    bump_model: 'neato' (switches by bearing, none at the rear) or 'gazebo' (any contact
    closes all four); friction: CONTACT_FRICTION by default.
    """

    def __init__(self, world, rng=None, noise=True, radius_m=ROBOT_RADIUS_M,
                 wheel_accel_mps2=WHEEL_ACCEL_MPS2, bump_model='neato',
                 friction=CONTACT_FRICTION):
        if bump_model not in BUMP_MODELS:
            raise ValueError('bump_model %r: want one of %s' % (bump_model, ', '.join(BUMP_MODELS)))
        if not friction >= 0.0:
            raise ValueError('friction %r: want >= 0' % (friction,))
        self.world = world
        self.rng = rng if rng is not None else np.random.default_rng()
        self.noise = bool(noise)
        self.radius_m = radius_m
        self.wheel_accel_mps2 = wheel_accel_mps2
        self.bump_model = bump_model
        self.friction = float(friction)
        self.reset()

    # --- commands and resets -------------------------------------------------------------

    def reset(self, pose=None):
        """Back to the world's start (or pose), at rest, odometry and encoders at zero."""
        self.pose = Pose2D(*(pose if pose is not None else self.world.robot_start))
        self.target_wheels_mps = (0.0, 0.0)
        self.drive_mps = (0.0, 0.0)
        self.wheels_mps = (0.0, 0.0)
        self.twist_mps_radps = (0.0, 0.0)
        self.accel_g = (0.0, 0.0, 1.0)
        self.blocked = False
        self.bump = NO_BUMP
        self.contacts = []
        self.contact_points = []
        self.time_s = 0.0
        self._pressed_until_s = -math.inf
        self._static_ref = None     # (x, y, gap) of the last exact clearance; None forces one
        self._nearest_cache = None  # (x, y, distances, points) of the last world query
        self._encoder_errors = odometry.EncoderErrors(self.rng, self.noise)
        self.reset_odom()

    def reset_odom(self, pose=(0.0, 0.0, 0.0)):
        """Odometry pose to pose (default zero, the driver's reset_odom), encoders to zero."""
        self.odom_pose = Pose2D(*pose)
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
        if isinstance(legs, np.ndarray):
            legs = legs.tolist()    # rows of floats: the contact loops below walk them
        self.time_s += dt_s
        v_before = self.twist_mps_radps[0]
        ramp_mps = self.wheel_accel_mps2 * dt_s
        self.drive_mps = (_ramp(self.drive_mps[0], self.target_wheels_mps[0], ramp_mps),
                          _ramp(self.drive_mps[1], self.target_wheels_mps[1], ramp_mps))
        v, w = body_twist(*self.drive_mps)
        old = self.pose
        new = _arc(old, v, w, dt_s)
        self.blocked = False
        if v != 0.0:
            x, y, self.blocked = self._move(old.x, old.y, new.x - old.x, new.y - old.y, legs)
            if self.blocked:
                # the wheels roll what the body moved along its (mean) heading
                mid = old.yaw + 0.5 * w * dt_s
                v = ((x - old.x) * math.cos(mid) + (y - old.y) * math.sin(mid)) / dt_s \
                    if dt_s > 0.0 else 0.0
                new = Pose2D(x, y, new.yaw)
        self.pose = new
        left, right = v - w * HALF_WHEEL_BASE_M, v + w * HALF_WHEEL_BASE_M
        self.wheels_mps = (left, right)
        self.twist_mps_radps = (v, w)
        self._update_odometry(left * dt_s, right * dt_s, dt_s)
        self._update_accel(v_before, v, w, dt_s)
        self._update_bump(legs)

    def _move(self, x, y, dx, dy, legs):
        """Translate the body by (dx, dy) from (x, y) as far as contact lets it.

        Returns (x, y, blocked): where it ends, and whether a contact stopped or slowed it.
        """
        blocked = False
        for _ in range(CONTACT_PASSES):
            normals = self._contact_normals(x, y, legs)
            if normals:
                dx, dy, cut = _slide(dx, dy, normals, self.friction)
                blocked = blocked or cut
            if dx == 0.0 and dy == 0.0:
                break
            fraction = self._free_fraction(Pose2D(x, y, 0.0), Pose2D(x + dx, y + dy, 0.0), legs)
            x, y = x + fraction * dx, y + fraction * dy
            if fraction >= 1.0:
                break
            blocked = True
            dx, dy = (1.0 - fraction) * dx, (1.0 - fraction) * dy
        return x, y, blocked

    def _contact_normals(self, x, y, legs):
        """Unit normals (from the touch point to the centre) of what the body at (x, y)
        touches within CONSTRAINT_GAP_M."""
        normals = []
        if self._static_gap_lower_bound(x, y) <= CONSTRAINT_GAP_M:
            dist, points = self._closest_points(x, y)
            gap = dist - self.radius_m
            self._static_ref = (x, y, float(gap.min()) if len(gap) else math.inf)
            for px, py in points[gap <= CONSTRAINT_GAP_M]:
                normals.append(_unit(x - px, y - py))
        if legs is not None:
            for lx, ly, lr in legs:
                if math.hypot(lx - x, ly - y) - lr - self.radius_m <= CONSTRAINT_GAP_M:
                    normals.append(_unit(x - lx, y - ly))
        return [n for n in normals if n is not None]

    def _free_fraction(self, old, new, legs):
        """The largest part of the step old -> new that keeps the body out of everything."""
        if self._static_gap_lower_bound(new.x, new.y) >= 0.0 and _legs_gap(new.x, new.y, legs,
                                                                          self.radius_m) >= 0.0:
            return 1.0        # far from every wall and leg: no exact check needed
        gap_new = self._clearance(new.x, new.y, legs)
        if gap_new >= 0.0:
            return 1.0
        # never deeper into anything than the body already is (round-off while sliding)
        allowed = min(0.0, self._clearance(old.x, old.y, legs)) - OVERLAP_SLACK_M
        if gap_new >= allowed:
            return 1.0
        low, high = 0.0, 1.0
        for _ in range(BISECTION_STEPS):
            mid = 0.5 * (low + high)
            if self._clearance(old.x + mid * (new.x - old.x), old.y + mid * (new.y - old.y),
                               legs) >= allowed:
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
        dist, _ = self._closest_points(x, y)
        static = (float(dist.min()) if len(dist) else math.inf) - self.radius_m
        self._static_ref = (x, y, static)
        return min(static, _legs_gap(x, y, legs, self.radius_m))

    def _closest_points(self, x, y):
        """world.closest_points(x, y), remembered for the last point asked (the world is
        static: a step's end is asked again by the switches and by the next step)."""
        cache = self._nearest_cache
        if cache is None or cache[0] != x or cache[1] != y:
            cache = self._nearest_cache = (x, y) + tuple(self.world.closest_points(x, y))
        return cache[2], cache[3]

    # --- sensors -------------------------------------------------------------------------

    def _update_odometry(self, dl_m, dr_m, dt_s):
        """The encoders count the wheels' distances (with their errors); odometry integrates them."""
        dl_m, dr_m = self._encoder_errors.counted(dl_m, dr_m)
        self.odom_pose, ds, dth = odometry.integrate(self.odom_pose, dl_m, dr_m)
        self.odom_twist_mps_radps = (ds / dt_s, dth / dt_s) if dt_s > 0 else (0.0, 0.0)
        self.encoders_m = (self.encoders_m[0] + dl_m, self.encoders_m[1] + dr_m)

    def _update_accel(self, v_before, v, w, dt_s):
        ax = (v - v_before) / dt_s if dt_s > 0 else 0.0
        ay = v * w      # centripetal
        self.accel_g = (ax / GRAVITY_MPS2, ay / GRAVITY_MPS2, 1.0)

    def accel_reading(self):
        """What the accelerometer reads now (x, y, z in g): accel_g with its noise, drawn for
        each reading (not each step: nothing else draws from the robot's stream after its
        encoder errors, so a run that reads no accelerometer, as the evaluator's, draws none)."""
        if not self.noise:
            return self.accel_g
        noise = self.rng.normal(0.0, ACCEL_NOISE_SIGMA_G, size=3).tolist()
        return tuple(a + n for a, n in zip(self.accel_g, noise))

    def _update_bump(self, legs):
        """Close the switches on the sides where the body touches something."""
        x, y, yaw = self.pose
        touches = []
        if self._static_gap_lower_bound(x, y) <= CONTACT_TOLERANCE_M:
            dist, points = self._closest_points(x, y)
            touching = dist - self.radius_m <= CONTACT_TOLERANCE_M
            touches += [(px, py) for px, py in points[touching]]
            gap = float(dist.min()) - self.radius_m if len(dist) else math.inf
            self._static_ref = (x, y, gap)
        if legs is not None:
            for lx, ly, lr in legs:
                centre_d = math.hypot(lx - x, ly - y)
                if centre_d - lr - self.radius_m <= CONTACT_TOLERANCE_M:
                    # the leg's surface point nearest the body's centre
                    k = (centre_d - lr) / centre_d if centre_d > 0.0 else 0.0
                    touches.append((x + (lx - x) * k, y + (ly - y) * k))
        pressed = self.time_s < self._pressed_until_s
        if not touches and not pressed:
            self.contact_points, self.contacts, self.bump = [], [], NO_BUMP  # the usual step
            return
        self.contact_points = [Contact(wrap_angle(math.atan2(py - y, px - x) - yaw),
                                       float(px), float(py)) for px, py in touches]
        self.contacts = [c.bearing_rad for c in self.contact_points]
        if self.bump_model == 'gazebo':
            switches = list(ALL_PRESSED if self.contacts else NO_BUMP)
        else:
            switches = [False, False, False, False]
            for b in self.contacts:
                for i, closed in enumerate(switches_for_bearing(b)):
                    switches[i] = switches[i] or closed
        if pressed:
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


def contact_sectors(bearings_rad):
    """Flags for CONTACT_SECTORS (leftFront, leftSide, rightFront, rightSide, rear): where
    on the body the touches at these bearings are. Front and side sectors are the bump
    switches' (switches_for_bearing); rear is everything behind SIDE_HALF_ANGLE_RAD, where
    the Neato has no switch."""
    flags = [False] * len(CONTACT_SECTORS)
    for b in bearings_rad:
        switches = switches_for_bearing(b)
        if any(switches):
            flags[:4] = [f or s for f, s in zip(flags[:4], switches)]
        else:
            flags[4] = True
    return tuple(flags)


def _slide(dx, dy, normals, friction):
    """The translation (dx, dy) against surfaces of unit normals: (dx, dy, cut).

    The part into each surface is removed, the part along it is shortened by friction
    times the removed part (Coulomb), the part away from it is kept. When the surfaces
    leave no direction free (a wedge), the body stays put.
    """
    cut = False
    for _ in range(len(normals) + 1):
        changed = False
        for nx, ny in normals:
            into = dx * nx + dy * ny
            if into >= 0.0:
                continue
            tx, ty = dx - into * nx, dy - into * ny
            along = math.hypot(tx, ty)
            keep = max(0.0, 1.0 - friction * -into / along) if along > 0.0 else 0.0
            dx, dy = tx * keep, ty * keep
            cut = changed = True
        if not changed:
            break
    if any(dx * nx + dy * ny < -OVERLAP_SLACK_M for nx, ny in normals):
        return 0.0, 0.0, True
    return dx, dy, cut


def _unit(x, y):
    """(x, y) / |(x, y)|, None for a zero vector."""
    n = math.hypot(x, y)
    return (x / n, y / n) if n > 0.0 else None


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
