"""neato.py: the scan reader, the bump decoder and the driver's wheel arithmetic."""
import math

import numpy as np
from hypothesis import given, settings, strategies as st

from warmup_project import neato

INC = math.pi / 180.0


def neato_ranges(**beams):
    r = [0.0] * neato.SCAN_BEAMS
    for index, value in beams.items():
        r[int(index[1:])] = value
    return r


def test_index_is_degrees_ccw_from_the_front_in_base_link():
    scan = neato.scan_to_points(neato_ranges(i0=2.0, i90=1.0, i270=1.5), -math.pi, INC)
    xy = {tuple(np.round(p, 3)) for p in scan.xy}
    lx = neato.LASER_X_M
    assert (round(lx + 2.0, 3), 0.0) in xy            # ahead
    assert (round(lx, 3), 1.0) in xy                  # left, seen from 0.10 m behind centre
    assert (round(lx, 3), -1.5) in xy                 # right


def test_missing_returns_in_every_spelling_are_dropped():
    r = neato_ranges(i10=0.0, i20=float('nan'), i30=float('inf'), i40=-1.0, i50=0.01, i60=7.0,
                     i70=1.0)
    scan = neato.scan_to_points(r, -math.pi, INC, 0.02, 5.0)
    assert len(scan) == 1 and scan.beams == 361


def test_last_beam_repeats_the_first_and_counts_once():
    scan = neato.scan_to_points([1.0] * 361, -math.pi, INC)
    assert len(scan) == 360


def test_other_lengths_use_the_header_angles():
    # 36 beams every 10 degrees in a frame aligned with base_link
    r = [0.0] * 36
    r[9] = 1.0
    scan = neato.scan_to_points(r, 0.0, math.radians(10), laser_pose=(0.0, 0.0, 0.0))
    assert np.allclose(scan.xy, [[0.0, 1.0]], atol=1e-9)


def test_unreadable_scans_are_refused():
    for args in (([], -math.pi, INC), ([1.0], float('nan'), INC), ([1.0], 0.0, 0.0)):
        try:
            neato.scan_to_points(*args)
        except neato.ScanError:
            continue
        raise AssertionError('accepted %r' % (args,))


def test_window_wraps_through_the_back():
    scan = neato.scan_to_points(neato_ranges(i175=1.0, i185=1.0, i90=1.0), -math.pi, INC,
                                laser_pose=(0.0, 0.0, math.pi))
    assert len(scan.in_window(math.radians(170), math.radians(-170))) == 2
    assert len(scan.in_window(-math.pi, math.pi)) == 3


@settings(max_examples=200)
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=1, max_size=400),
       st.floats(min_value=-4, max_value=4), st.floats(min_value=1e-3, max_value=0.1))
def test_any_scan_gives_finite_points_or_a_refusal(ranges, angle_min, inc):
    try:
        scan = neato.scan_to_points(ranges, angle_min, inc)
    except neato.ScanError:
        return
    assert np.all(np.isfinite(scan.xy))
    assert np.all(scan.range_m <= neato.SCAN_RANGE_MAX_M + 0.2)


def test_bump_in_both_types():
    Bump2017 = neato.bump_2017_type()
    assert Bump2017._type == 'neato_node/Bump'
    assert Bump2017._md5sum == '459d87767ce0f2ebdc162046e9ad2c13'     # the recordings' (NEATO.md)
    assert neato.bump_from_msg(Bump2017(leftFront=1, rightSide=1)) == \
        neato.Bump(True, False, False, True)
    from std_msgs.msg import Int8MultiArray
    bump = neato.bump_from_msg(Int8MultiArray(data=[0, 0, 1, 0]))
    assert bump.right_front and neato.front_pressed(bump) and not bump.left_front
    assert neato.bump_to_values(bump) == [0, 0, 1, 0]


def test_a_2017_bump_goes_over_the_wire_as_the_driver_sends_it():
    import io
    buff = io.BytesIO()
    neato.bump_2017_type()(leftFront=1, leftSide=0, rightFront=0, rightSide=1).serialize(buff)
    assert buff.getvalue() == bytes([1, 0, 0, 1])       # four uint8, as the bags hold them


def test_bad_bumps_are_refused():
    from std_msgs.msg import Int8MultiArray
    for msg in (Int8MultiArray(data=[1, 0, 0]), Int8MultiArray(data=[])):
        try:
            neato.bump_from_msg(msg)
        except ValueError:
            continue
        raise AssertionError('accepted %r' % (msg,))
    try:
        neato.bump_from_values([1, 0, 0])
    except ValueError:
        pass
    else:
        raise AssertionError('accepted 3 switches')


@given(st.lists(st.integers(min_value=-128, max_value=127), max_size=8))
def test_any_int8_array_is_a_bump_or_a_refusal(data):
    try:
        bump = neato.bump_from_values(data)
    except ValueError:
        assert len(data) != 4
        return
    assert len(data) == 4 and all(isinstance(b, bool) for b in bump)


def test_driver_arithmetic():
    assert neato.wheel_speeds(0.2, 0.0) == (0.2, 0.2)
    left, right = neato.wheel_speeds(0.0, 1.0)
    assert math.isclose(left, -0.124) and math.isclose(right, 0.124)
    # 0.3 m/s and a turn: scaled down together, so the turn radius is kept
    left, right = neato.wheel_speeds(0.3, 1.0)
    assert math.isclose(max(abs(left), abs(right)), 0.3)
    assert math.isclose((right - left) / (right + left), (2 * 0.124) / (2 * 0.3))
    assert neato.wheel_speeds(float('nan'), 0.0) == (0.0, 0.0)


@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(allow_nan=True,
                                                                 allow_infinity=True))
def test_any_command_fits_the_robot(v, w):
    lin, ang = neato.clamp_twist(v, w)
    assert math.isfinite(lin) and math.isfinite(ang)
    left, right = neato.wheel_speeds(lin, ang)
    assert abs(left) <= neato.MAX_WHEEL_MPS + 1e-9 and abs(right) <= neato.MAX_WHEEL_MPS + 1e-9
