"""The Neato's contract, as ../shared/NEATO.md reads it off the real robot.

One reader of scans, one decoder of bump switches, the driver's wheel
arithmetic and the robot's dimensions. Pure: plain numbers in, plain numbers
out. No rospy. The two bump types: the nodes subscribe to the Noetic driver's
std_msgs/Int8MultiArray; the 2017-2018 driver's neato_node/Bump (every recording in
../shared/bags) is read by the bag tools through rosbag, and turned into the Noetic type
for the nodes by bump_relay, with the message class bump_2017_type() builds from its
definition (its md5 sum is the recordings').
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import clamp, to_parent_array

# --- The robot -----------------------------------------------------------------
WHEEL_BASE_M = 0.248            # distance between the wheels
HALF_WHEEL_BASE_M = WHEEL_BASE_M / 2.0
MAX_WHEEL_MPS = 0.3             # the driver scales a command down to fit this
MAX_LINEAR_MPS = MAX_WHEEL_MPS
MAX_ANGULAR_RADPS = MAX_WHEEL_MPS / HALF_WHEEL_BASE_M   # about 2.42 rad/s on the spot
ROBOT_RADIUS_M = 0.165          # about 0.33 m across

# --- The laser -----------------------------------------------------------------
LASER_FRAME = 'base_laser_link'
BASE_FRAME = 'base_link'
ODOM_FRAME = 'odom'
# base_link -> base_laser_link: translation (m) and yaw (rad)
LASER_X_M, LASER_Y_M, LASER_Z_M, LASER_YAW_RAD = -0.1016, 0.0, 0.0889, math.pi
LASER_POSE = (LASER_X_M, LASER_Y_M, LASER_YAW_RAD)
SCAN_BEAMS = 361
SCAN_ANGLE_MIN_RAD = -math.pi
SCAN_ANGLE_MAX_RAD = math.pi
SCAN_INCREMENT_RAD = math.pi / 180.0
SCAN_RANGE_MIN_M = 0.02
SCAN_RANGE_MAX_M = 5.0
SCAN_TIME_S = 0.2
MIN_VISIBLE_RANGE_M = 0.20      # nearer than this, the real laser sees nothing
NO_RETURN = 0.0                 # what the robot sends for a missing beam

# --- Bump switches ---------------------------------------------------------------
Bump = namedtuple('Bump', 'left_front left_side right_front right_side')
NO_BUMP = Bump(False, False, False, False)
BUMP_TYPE_2017 = 'neato_node/Bump'
# neato_node/Bump exactly as the 2017 driver declares it (NEATO.md), and its md5 sum
BUMP_2017_DEFINITION = 'uint8 leftFront\nuint8 leftSide\nuint8 rightFront\nuint8 rightSide\n'
BUMP_2017_MD5 = '459d87767ce0f2ebdc162046e9ad2c13'
_bump_2017_class = []           # built once, on first use


class ScanError(ValueError):
    """A LaserScan that cannot be read at all (wrong shape, bad angles)."""


class Scan(object):
    """A Neato scan turned into points in base_link.

    Attributes (numpy arrays over the beams that hold a return):
      bearing_rad  bearing of each return from base_link's origin, [-pi, pi)
      range_m      distance of each return from base_link's origin
      xy           (N, 2) points in base_link, metres
    and `beams`, the number of beams in the scan, `valid_fraction`.
    """

    def __init__(self, xy, beams):
        self.xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self.beams = int(beams)
        self.range_m = np.hypot(self.xy[:, 0], self.xy[:, 1])
        self.bearing_rad = np.arctan2(self.xy[:, 1], self.xy[:, 0])

    def __len__(self):
        return len(self.xy)

    @property
    def valid_fraction(self):
        return float(len(self.xy)) / self.beams if self.beams else 0.0

    def in_window(self, min_bearing_rad, max_bearing_rad, max_range_m=float('inf'),
                  min_range_m=0.0):
        """The points whose bearing lies in [min, max] (wrapping allowed) and range in bounds."""
        rel = (self.bearing_rad - min_bearing_rad) % (2.0 * math.pi)
        width = (max_bearing_rad - min_bearing_rad) % (2.0 * math.pi)
        if max_bearing_rad - min_bearing_rad >= 2.0 * math.pi:
            width = 2.0 * math.pi
        mask = (rel <= width) & (self.range_m <= max_range_m) & (self.range_m >= min_range_m)
        return self.xy[mask]


def scan_to_points(ranges, angle_min_rad, angle_increment_rad, range_min_m=SCAN_RANGE_MIN_M,
                   range_max_m=SCAN_RANGE_MAX_M, laser_pose=LASER_POSE):
    """Read a scan: ranges plus the header's angles and the laser's pose in base_link.

    0.0, NaN, inf, negative values and values outside [range_min, range_max]
    are "no return". Bearings come from angle_min and angle_increment and the
    laser's TF (laser_pose = (x, y, yaw) in base_link), never from an index.
    Raises ScanError for a scan that cannot be read (no beams, non-finite or
    zero increment).
    """
    r = np.asarray(ranges, dtype=float).ravel()
    if r.size == 0:
        raise ScanError('scan has no beams')
    if not (math.isfinite(angle_min_rad) and math.isfinite(angle_increment_rad)) \
            or angle_increment_rad == 0.0:
        raise ScanError('scan angles are not usable (angle_min=%r, angle_increment=%r)'
                        % (angle_min_rad, angle_increment_rad))
    lo = range_min_m if math.isfinite(range_min_m) and range_min_m > 0 else SCAN_RANGE_MIN_M
    hi = range_max_m if math.isfinite(range_max_m) and range_max_m > lo else SCAN_RANGE_MAX_M
    with np.errstate(invalid='ignore'):
        valid = np.isfinite(r) & (r >= lo) & (r <= hi)
    # ranges[360] repeats ranges[0] on the Neato: drop a beam that duplicates the first bearing
    n = r.size
    if n > 1 and abs(abs(angle_increment_rad) * (n - 1) - 2.0 * math.pi) < 1e-6:
        valid[-1] = False
    angles = angle_min_rad + angle_increment_rad * np.arange(n)
    rv, av = r[valid], angles[valid]
    xy = to_parent_array(laser_pose, np.column_stack((rv * np.cos(av), rv * np.sin(av))))
    return Scan(xy, n)


def scan_from_msg(msg, laser_pose=LASER_POSE):
    """scan_to_points on anything with LaserScan's fields (a message, or a test double)."""
    return scan_to_points(msg.ranges, msg.angle_min, msg.angle_increment,
                          msg.range_min, msg.range_max, laser_pose)


def bump_from_values(values):
    """Bump from [leftFront, leftSide, rightFront, rightSide]; anything non-zero is pressed.

    Raises ValueError if there are not exactly four values.
    """
    values = list(values)
    if len(values) != 4:
        raise ValueError('bump needs 4 switches [leftFront, leftSide, rightFront, rightSide], '
                         'got %d values' % len(values))
    return Bump(*[bool(v) for v in values])


def bump_from_msg(msg):
    """Bump from a std_msgs/Int8MultiArray (Noetic driver) or a neato_node/Bump (2017)."""
    if hasattr(msg, 'leftFront'):
        return bump_from_values([msg.leftFront, msg.leftSide, msg.rightFront, msg.rightSide])
    return bump_from_values(msg.data)


def bump_to_values(bump):
    """[leftFront, leftSide, rightFront, rightSide] as 0 or 1: an Int8MultiArray's data."""
    return [int(bool(v)) for v in bump]


def bump_2017_type():
    """The neato_node/Bump message class, generated from BUMP_2017_DEFINITION (genpy), for
    subscribing to a 2017 driver or a recording played back. Its md5 sum is checked."""
    if not _bump_2017_class:
        from genpy.dynamic import generate_dynamic
        cls = generate_dynamic(BUMP_TYPE_2017, BUMP_2017_DEFINITION)[BUMP_TYPE_2017]
        if cls._md5sum != BUMP_2017_MD5:
            raise RuntimeError('neato_node/Bump built with md5 %s, the driver has %s'
                               % (cls._md5sum, BUMP_2017_MD5))
        _bump_2017_class.append(cls)
    return _bump_2017_class[0]


def any_pressed(bump):
    return any(bump)


def pressed_names(bump):
    """The pressed switches' names, e.g. 'left_front, right_front', or 'none'."""
    return ', '.join(name for name, on in zip(Bump._fields, bump) if on) or 'none'


def front_pressed(bump):
    return bool(bump.left_front or bump.right_front)


# --- The driver's wheel arithmetic ----------------------------------------------------

def wheel_speeds(linear_mps, angular_radps):
    """(left, right) wheel speeds in m/s, as the Noetic driver computes them.

    left = v - w * 0.124, right = v + w * 0.124; if either exceeds 0.3 m/s both
    are scaled down by the same factor. Non-finite input gives (0, 0).
    """
    if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
        return 0.0, 0.0
    left = linear_mps - angular_radps * HALF_WHEEL_BASE_M
    right = linear_mps + angular_radps * HALF_WHEEL_BASE_M
    biggest = max(abs(left), abs(right))
    if biggest > MAX_WHEEL_MPS:
        scale = MAX_WHEEL_MPS / biggest
        left, right = left * scale, right * scale
    return left, right


def body_twist(left_mps, right_mps):
    """(linear m/s, angular rad/s) of the body for given wheel speeds."""
    return 0.5 * (left_mps + right_mps), (right_mps - left_mps) / WHEEL_BASE_M


def limit_twist(linear_mps, angular_radps):
    """The twist the robot will actually execute: the driver's scaling applied.

    Use it in controllers so that what they command is what happens. Non-finite
    input gives a stop.
    """
    return body_twist(*wheel_speeds(linear_mps, angular_radps))


def clamp_twist(linear_mps, angular_radps, max_linear_mps=MAX_LINEAR_MPS,
                max_angular_radps=MAX_ANGULAR_RADPS):
    """Clamp each component separately, then fit the wheels (non-finite -> stop)."""
    if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
        return 0.0, 0.0
    return limit_twist(clamp(linear_mps, -max_linear_mps, max_linear_mps),
                       clamp(angular_radps, -max_angular_radps, max_angular_radps))
