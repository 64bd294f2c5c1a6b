"""geometry.py: angle wrapping, quaternions, frames."""
import math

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
