"""control.clearance: the forward speed a square may have, given what the laser sees."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from warmup_project.control.clearance import ClearanceLimit, sweep_ahead_m

R = 0.17
MAX = 0.3


def limit_of(points, **kwargs):
    return ClearanceLimit(R, **kwargs).compute(np.array(points, dtype=float).reshape(-1, 2), MAX)


def test_nothing_seen_full_speed():
    assert limit_of([]) == (MAX, False)
    assert limit_of([(-2.0, 0.0), (0.0, 3.0)]) == (MAX, False)   # behind, far beside


def test_something_in_the_strip_ahead_slows_then_blocks():
    far, near, stop = limit_of([(1.5, 0.0)]), limit_of([(0.45, 0.05)]), limit_of([(0.3, 0.0)])
    assert far == (MAX, False)
    assert near[1] is False and 0.05 <= near[0] < 0.2
    assert stop == (0.0, True)


def test_speed_never_stalls_short_of_the_stop():
    v, blocked = limit_of([(0.3201, 0.0)])
    assert not blocked and v == pytest.approx(0.05, abs=1e-3)


def test_a_leg_beside_the_body_makes_it_crawl():
    v, blocked = limit_of([(0.0, R + 0.05)])     # 5 cm from the left side
    assert not blocked and v == pytest.approx(0.05)
    v, _ = limit_of([(0.0, R + 0.25)])            # further off: faster
    assert 0.05 < v < MAX
    v, _ = limit_of([(0.0, R + 0.5)])
    assert v == MAX


def test_without_a_side_margin_only_what_lies_ahead_limits():
    # PersonFollow's: the person it follows is near it by design, beside as well as ahead
    assert limit_of([(0.0, R + 0.05)], side_margin_m=None) == (MAX, False)
    assert limit_of([(0.3, 0.0)], side_margin_m=None) == (0.0, True)


def test_non_finite_points_are_ignored():
    assert limit_of([(math.nan, 0.0), (math.inf, 0.0)]) == (MAX, False)


@given(st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5)), max_size=50))
def test_limit_is_within_zero_and_max(points):
    v, blocked = limit_of(points)
    assert 0.0 <= v <= MAX
    assert not blocked or v == 0.0


def test_refuses_a_zero_ramp():
    with pytest.raises(ValueError):
        ClearanceLimit(R, side_ramp_m=0.0)


def test_what_lies_past_the_end_of_the_side_does_not_block():
    from warmup_project.control.clearance import ClearanceLimit
    limit = ClearanceLimit(0.165)
    wall_ahead = [(0.3, y) for y in (-0.1, 0.0, 0.1)]
    assert limit.compute(wall_ahead, 0.3)[1]                        # in the way
    assert limit.compute(wall_ahead, 0.3, remaining_m=0.5)[1]       # still in the way
    speed, blocked = limit.compute(wall_ahead, 0.3, remaining_m=0.05)
    assert not blocked and speed > 0.0                              # the turn comes first


def test_a_wall_the_body_passes_at_the_end_of_the_side_does_not_block():
    # the side ends 0.155 m ahead; a wall runs at 40 degrees to the way, crossing the heading
    # 0.545 m ahead: the body at the end of the side keeps 8 cm from it, though the wall cuts
    # into the strip of the body's width 0.31 m ahead, inside the stop distance
    t = np.linspace(-1.0, 1.0, 201)
    wall = np.column_stack((0.545 + t * math.cos(math.radians(40.0)),
                            t * math.sin(math.radians(40.0))))
    limit = ClearanceLimit(0.165)
    strip = wall[np.abs(wall[:, 1]) <= limit.half_width_m]
    assert strip[:, 0].min() < limit.stop_ahead_m       # a strip would call it blocked
    assert limit.compute(wall, MAX, remaining_m=0.155)[1] is False
    assert sweep_ahead_m(wall, limit.half_width_m) - limit.half_width_m == pytest.approx(
        0.24, abs=0.01)                                 # driven on, the body meets it then


@given(st.floats(0.01, 2.0), st.floats(-0.3, 0.3))
def test_the_sweep_is_where_the_driven_disc_first_touches_the_point(x, y):
    r = 0.2
    ahead = sweep_ahead_m([(x, y)], r)
    if abs(y) > r:
        assert ahead == math.inf                    # the disc passes it by
        return
    travel = ahead - r
    if travel < 0.0:                                # inside the disc already
        assert math.hypot(x, y) < r + 1e-9
        return
    assert math.hypot(x - travel, y) == pytest.approx(r, abs=1e-6)
    if travel > 0.01:
        assert math.hypot(x - (travel - 0.01), y) > r


def test_the_sweep_ignores_what_is_behind_or_not_finite():
    assert sweep_ahead_m([(-0.05, 0.0), (float('nan'), 0.0), (0.4, float('inf'))], 0.2) \
        == math.inf
    assert sweep_ahead_m([], 0.2) == math.inf


def test_a_leg_just_off_the_line_past_the_corner_is_never_touched():
    # a side with 1 m left; a leg 0.15 m to the left of the line, 0.15 m past its end: the
    # robot may drive the side to its end (it turns on the spot there), but its body keeps the
    # sweep margin from the leg all the way
    limit = ClearanceLimit(0.165)
    for k in range(101):
        s = 0.01 * k
        speed, blocked = limit.compute([(1.15 - s, 0.15)], MAX, remaining_m=1.0 - s)
        assert math.hypot(1.15 - s, 0.15) - 0.165 >= 0.03
        if blocked:
            break


def test_beside_points_given_apart_judge_the_crawl_and_all_points_the_way_ahead():
    # DriveSquare gives what is not background as beside_xy: a wall beside, settled, keeps
    # it under settled_beside_mps, no crawl; a leg beside that moves makes it crawl; what is
    # ahead stops it always
    wall = [(x, -(R + 0.05)) for x in np.linspace(-0.1, 0.5, 7)]
    assert ClearanceLimit(R).compute(np.array(wall), MAX, beside_xy=np.zeros((0, 2))) == \
        (pytest.approx(0.15), False)
    far_wall = [(x, -(R + 0.2)) for x in np.linspace(-0.1, 0.5, 7)]
    assert ClearanceLimit(R).compute(np.array(far_wall), MAX,
                                     beside_xy=np.zeros((0, 2))) == (MAX, False)
    v, _ = ClearanceLimit(R).compute(np.array(wall), MAX, beside_xy=np.array(wall[:1]))
    assert v == pytest.approx(0.05)
    assert ClearanceLimit(R).compute(np.array([(0.3, 0.0)]), MAX,
                                     beside_xy=np.zeros((0, 2))) == (0.0, True)


def test_a_leg_against_the_side_does_not_hold_the_robot_but_one_ahead_does():
    # a person's leg (radius 0.06 m) pressed against the left of a 0.165 m body, its centre
    # 2.5 cm behind the wheels' axis: its near face reaches a little ahead of the axis, and
    # driving on only draws away from it (the state machine's square stood still for good)
    body = 0.165
    leg = np.array([(-0.025 + 0.06 * math.cos(a), 0.22 + 0.06 * math.sin(a))
                    for a in np.linspace(-math.pi, 0.0, 13)])
    v, blocked = ClearanceLimit(body).compute(leg, MAX)
    assert not blocked and v > 0.0
    # the same leg 0.1 m further ahead, where driving on runs into it: blocked
    v, blocked = ClearanceLimit(body).compute(leg + (0.1, 0.0), MAX)
    assert blocked and v == 0.0
    # a wall along the side within the sweep's margin still holds it, as before
    wall = [(x, 0.18) for x in np.arange(-0.2, 0.5, 0.02)]
    assert ClearanceLimit(body).compute(np.array(wall), MAX)[1]
    assert ClearanceLimit(body, graze_m=0.0).compute(leg, MAX)[1]    # without the rule: held
