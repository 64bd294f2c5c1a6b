"""geometry.py: angle wrapping, quaternions, frames."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from warmup_project import geometry as g

angles = st.floats(min_value=-1e4, max_value=1e4, allow_nan=False)


@given(angles)
def test_wrap_is_in_range_and_equivalent(a):
    w = g.wrap_angle(a)
    assert -math.pi <= w < math.pi
    assert abs(math.sin(w) - math.sin(a)) < 1e-6 and abs(math.cos(w) - math.cos(a)) < 1e-6


def test_angle_diff_takes_the_short_way():
    assert abs(g.angle_diff(math.radians(179), math.radians(-179)) - math.radians(-2)) < 1e-9
    assert abs(g.angle_diff(0.1, -0.1) - 0.2) < 1e-12


@given(st.floats(min_value=-math.pi, max_value=math.pi - 1e-9))
def test_yaw_quaternion_round_trip(yaw):
    assert abs(g.angle_diff(g.yaw_from_quaternion(*g.quaternion_from_yaw(yaw)), yaw)) < 1e-9


def test_yaw_of_non_unit_and_bad_quaternions():
    x, y, z, w = g.quaternion_from_yaw(1.0)
    assert abs(g.yaw_from_quaternion(3 * x, 3 * y, 3 * z, 3 * w) - 1.0) < 1e-9
    assert math.isnan(g.yaw_from_quaternion(0, 0, 0, 0))
    assert math.isnan(g.yaw_from_quaternion(float('nan'), 0, 0, 1))


quaternion_parts = st.floats(min_value=-2.0, max_value=2.0, allow_nan=False)


@given(quaternion_parts, quaternion_parts, quaternion_parts, quaternion_parts)
def test_yaw_is_tfs(x, y, z, w):
    """The closed form is tf.transformations' arithmetic: the same yaw, any quaternion (tf
    sums the squares with numpy.dot, whose order a BLAS may change: the last bit may differ)."""
    from tf import transformations
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if norm < g.MIN_QUATERNION_NORM:
        return
    expected = transformations.euler_from_quaternion([v / norm for v in (x, y, z, w)])[2]
    assert g.yaw_from_quaternion(x, y, z, w) == pytest.approx(expected, rel=1e-14, abs=1e-14)


@given(angles, st.floats(min_value=0.1, max_value=10.0))
def test_yaw_of_a_rotation_about_z_is_tfs_to_the_last_bit(yaw, scale):
    """What the robot and the simulator send: x = y = 0, where no sum's order matters."""
    from tf import transformations
    q = [0.0, 0.0, scale * math.sin(0.5 * yaw), scale * math.cos(0.5 * yaw)]
    norm = math.sqrt(sum(v * v for v in q))
    expected = transformations.euler_from_quaternion([v / norm for v in q])[2]
    assert g.yaw_from_quaternion(*q) == expected


@given(angles)
def test_quaternion_is_tfs_to_the_last_bit(yaw):
    from tf import transformations
    expected = transformations.quaternion_from_euler(0.0, 0.0, yaw)
    assert g.quaternion_from_yaw(yaw) == tuple(float(v) for v in expected)


def test_yaw_at_pitch_ninety_is_zero_as_tf_says():
    s = math.sqrt(0.5)
    assert g.yaw_from_quaternion(0.0, s, 0.0, s) == 0.0


def test_frames_compose_and_invert():
    a = g.Pose2D(1.0, 2.0, math.pi / 2)
    assert all(abs(u - v) < 1e-9 for u, v in zip(g.to_parent(a, (1.0, 0.0)), (1.0, 3.0)))
    assert all(abs(u - v) < 1e-9 for u, v in zip(g.to_local(a, (1.0, 3.0)), (1.0, 0.0)))
    ident = g.compose(a, g.inverse(a))
    assert all(abs(v) < 1e-9 for v in ident)


def test_all_finite():
    assert g.all_finite(1.0, 2)
    assert not g.all_finite(1.0, float('inf'))
    assert not g.all_finite('a')


@given(st.floats(-10.0, 10.0), st.floats(-10.0, 10.0), st.floats(-10.0, 10.0))
def test_rotate_keeps_length_and_undoes_itself(x, y, yaw):
    rx, ry = g.rotate(yaw, (x, y))
    assert math.hypot(rx, ry) == pytest.approx(math.hypot(x, y), abs=1e-9)
    bx, by = g.rotate(-yaw, (rx, ry))
    assert (bx, by) == pytest.approx((x, y), abs=1e-9)
    assert g.rotate(math.pi / 2.0, (1.0, 0.0)) == pytest.approx((0.0, 1.0))


def test_arrays_agree_with_points():
    pose = (1.0, -2.0, 0.7)
    pts = [(0.5, 0.1), (-1.0, 2.0)]
    assert g.to_parent_array(pose, pts) == pytest.approx(
        np.array([g.to_parent(pose, p) for p in pts]))
    assert g.to_local_array(pose, g.to_parent_array(pose, pts)) == \
        pytest.approx(np.array(pts))


def test_finite_points_drops_the_rows_with_nan_or_inf():
    pts = g.finite_points([1.0, 2.0, math.nan, 0.0, 3.0, math.inf, 4.0, 5.0])
    assert pts.tolist() == [[1.0, 2.0], [4.0, 5.0]]


def test_point_segment_distance_to_the_side_the_ends_and_a_point():
    seg = (0.0, 0.0, 2.0, 0.0)
    assert g.point_segment_distance((1.0, 0.5), seg) == pytest.approx(0.5)     # beside
    assert g.point_segment_distance((-3.0, 4.0), seg) == pytest.approx(5.0)    # past an end
    assert g.point_segment_distance((5.0, -4.0), seg) == pytest.approx(5.0)    # past the other
    assert g.point_segment_distance((1.0, 0.0), seg) == 0.0                     # on it
    assert g.point_segment_distance((3.0, 4.0), (0.0, 0.0, 0.0, 0.0)) == pytest.approx(5.0)


@given(st.floats(-5.0, 5.0), st.floats(-5.0, 5.0), st.floats(-5.0, 5.0), st.floats(-5.0, 5.0))
def test_point_segment_distance_lies_between_the_line_and_the_nearer_end(px, py, bx, by):
    d = g.point_segment_distance((px, py), (0.0, 0.0, bx, by))
    assert d <= min(math.hypot(px, py), math.hypot(px - bx, py - by)) + 1e-12
    length = math.hypot(bx, by)
    if length > 1e-6:       # no nearer than the line through the segment
        assert d >= abs(px * by - py * bx) / length - 1e-9
