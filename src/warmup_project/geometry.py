"""The one place for plane geometry: angle wrapping, yaw <-> quaternion, 2-D poses.

Quaternions: the closed forms of tf.transformations' euler_from_quaternion and
quaternion_from_euler for a rotation about z (the same arithmetic, so the same values: to the
last bit for rotations about z, which is what the robot and the simulator send; a unit test
holds them to tf's), without its 4x4 matrices (the simulator and every
controller convert a few hundred quaternions a second); a quaternion that is no rotation
gives NaN rather than a made-up heading. The 2-D rotations
(rotate, and the frame changes built on it) are written here once, plain and vectorised.
No rospy. Angles are radians everywhere.
A pose is (x, y, yaw): metres, metres, radians, in some named frame.
"""
import math
from collections import namedtuple

import numpy as np

MIN_QUATERNION_NORM = 1e-9      # below this a quaternion is no rotation at all
GIMBAL_EPS = np.finfo(float).eps * 4.0  # tf.transformations' _EPS: pitch at +-90 deg, no yaw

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
    if not math.isfinite(norm) or norm < MIN_QUATERNION_NORM:
        return float('nan')
    x, y, z, w = x / norm, y / norm, z / norm, w / norm
    # tf's euler_from_quaternion(q, 'sxyz'): the rotation matrix of q scaled by sqrt(2 / |q|^2),
    # yaw = atan2(M[1][0], M[0][0]), and 0 where the pitch is +-90 deg
    k = math.sqrt(2.0 / (x * x + y * y + z * z + w * w))
    x, y, z, w = x * k, y * k, z * k, w * k
    m10, m00 = x * y + z * w, 1.0 - y * y - z * z
    if math.sqrt(m00 * m00 + m10 * m10) <= GIMBAL_EPS:
        return 0.0
    return math.atan2(m10, m00)


def quaternion_from_yaw(yaw_rad):
    """(x, y, z, w) of a rotation by yaw about z."""
    return (0.0, 0.0, math.sin(0.5 * yaw_rad), math.cos(0.5 * yaw_rad))


def rotate(yaw_rad, vector):
    """A vector (x, y) turned by yaw: the frame's vector seen in its parent (minus yaw: the
    parent's vector seen in the frame)."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return (c * vector[0] - s * vector[1], s * vector[0] + c * vector[1])


def compose(a, b):
    """Pose b, given in the frame of pose a, expressed in a's parent frame."""
    x, y = to_parent(a, b)
    return Pose2D(x, y, wrap_angle(a[2] + b[2]))


def inverse(a):
    """The inverse of a pose: the parent frame seen from the pose."""
    x, y = rotate(-a[2], (-a[0], -a[1]))
    return Pose2D(x, y, wrap_angle(-a[2]))


def to_local(pose, point):
    """A point (x, y) in the parent frame, seen in the frame of pose."""
    return rotate(-pose[2], (point[0] - pose[0], point[1] - pose[1]))


def to_parent(pose, point):
    """A point (x, y) in the frame of pose, seen in the parent frame."""
    x, y = rotate(pose[2], point)
    return (pose[0] + x, pose[1] + y)


def finite_points(xy):
    """Points as an (N, 2) float array, the rows with a non-finite value dropped."""
    pts = np.asarray(xy, dtype=float).reshape(-1, 2)
    return pts[np.isfinite(pts).all(axis=1)]


def fit_line(xy):
    """The total-least-squares line through points (N, 2): (centre, unit direction, rms
    distance of the points to it). The direction's sign is arbitrary; one point gives +x."""
    pts = np.asarray(xy, dtype=float).reshape(-1, 2)
    c = pts.mean(axis=0)
    if len(pts) < 2:
        return c, np.array([1.0, 0.0]), 0.0
    _, s, vt = np.linalg.svd(pts - c, full_matrices=False)
    return c, vt[0], float(s[-1] / math.sqrt(len(pts)))


def rotate_array(yaw_rad, xy):
    """Vectors (N, 2) turned by yaw: an (N, 2) array."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.column_stack((c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1]))


def to_parent_array(pose, xy):
    """Points (N, 2) in the frame of pose, seen in the parent frame: an (N, 2) array."""
    return rotate_array(pose[2], xy) + np.array([pose[0], pose[1]], dtype=float)


def to_local_array(pose, xy):
    """Points (N, 2) in the parent frame, seen in the frame of pose: an (N, 2) array."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return rotate_array(-pose[2], xy - np.array([pose[0], pose[1]], dtype=float))


def arc_positions(linear_mps, angular_radps, times_s):
    """(len(times_s), 2): where a body driving at (v, w) from the origin, heading along x, is
    after each time: the exact arc (a straight line for w near 0)."""
    t = np.asarray(times_s, dtype=float)
    if abs(angular_radps) < 1e-9:
        return np.stack((linear_mps * t, np.zeros_like(t)), axis=1)
    r = linear_mps / angular_radps
    a = angular_radps * t
    return np.stack((r * np.sin(a), r * (1.0 - np.cos(a))), axis=1)


def distance(a, b):
    """Euclidean distance between two points (x, y, ...), using the first two values."""
    return math.hypot(a[0] - b[0], a[1] - b[1])


def clamp(value, low, high):
    """value limited to [low, high]."""
    return max(low, min(high, value))


def point_segment_distance(point, segment):
    """Distance from point (x, y) to the segment (x1, y1, x2, y2) (a point, when its ends meet)."""
    x1, y1, x2, y2 = segment
    ex, ey = x2 - x1, y2 - y1
    len2 = ex * ex + ey * ey
    u = 0.0 if len2 <= 0.0 else clamp(((point[0] - x1) * ex + (point[1] - y1) * ey) / len2,
                                      0.0, 1.0)
    return math.hypot(x1 + u * ex - point[0], y1 + u * ey - point[1])


def all_finite(*values):
    """True when every value is a finite number."""
    try:
        return all(math.isfinite(v) for v in values)
    except TypeError:
        return False
