"""The one place for plane geometry: angle wrapping, yaw <-> quaternion, 2-D poses.

Pure Python and numpy; no rospy. Angles are radians everywhere.
A pose is (x, y, yaw): metres, metres, radians, in some named frame.
"""
import math
from collections import namedtuple

import numpy as np

Pose2D = namedtuple('Pose2D', 'x y yaw')


def wrap_angle(angle_rad):
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def angle_diff(a_rad, b_rad):
    """The signed smallest rotation from b to a, in [-pi, pi)."""
    return wrap_angle(a_rad - b_rad)


def wrap_half_turn(angle_rad):
    """A line's direction (defined modulo pi) wrapped to [-pi/2, pi/2)."""
    return (angle_rad + math.pi / 2.0) % math.pi - math.pi / 2.0


def yaw_from_quaternion(x, y, z, w):
    """Yaw (rotation about z) of a quaternion; the quaternion need not be unit.

    Returns NaN if the quaternion is all zeros or not finite, so callers can
    refuse it instead of driving on a made-up heading.
    """
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if not math.isfinite(norm) or norm < 1e-9:
        return float('nan')
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw_rad):
    """(x, y, z, w) of a rotation by yaw about z."""
    half = 0.5 * yaw_rad
    return (0.0, 0.0, math.sin(half), math.cos(half))


def compose(a, b):
    """Pose b, given in the frame of pose a, expressed in a's parent frame."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return Pose2D(a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1],
                  wrap_angle(a[2] + b[2]))


def inverse(a):
    """The inverse of a pose: the parent frame seen from the pose."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return Pose2D(-c * a[0] - s * a[1], s * a[0] - c * a[1], wrap_angle(-a[2]))


def to_local(pose, point):
    """A point (x, y) in the parent frame, seen in the frame of pose."""
    dx, dy = point[0] - pose[0], point[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def to_parent(pose, point):
    """A point (x, y) in the frame of pose, seen in the parent frame."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (pose[0] + c * point[0] - s * point[1], pose[1] + s * point[0] + c * point[1])


def to_parent_array(pose, xy):
    """Points (N, 2) in the frame of pose, seen in the parent frame: an (N, 2) array."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.column_stack((pose[0] + c * xy[:, 0] - s * xy[:, 1],
                            pose[1] + s * xy[:, 0] + c * xy[:, 1]))


def to_local_array(pose, xy):
    """Points (N, 2) in the parent frame, seen in the frame of pose: an (N, 2) array."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    dx, dy = xy[:, 0] - pose[0], xy[:, 1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.column_stack((c * dx + s * dy, -s * dx + c * dy))


def distance(a, b):
    """Euclidean distance between two points (x, y, ...), using the first two values."""
    return math.hypot(a[0] - b[0], a[1] - b[1])


def clamp(value, low, high):
    """value limited to [low, high]."""
    return max(low, min(high, value))


def all_finite(*values):
    """True when every value is a finite number."""
    try:
        return all(math.isfinite(v) for v in values)
    except TypeError:
        return False
