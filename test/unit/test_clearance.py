"""control.clearance: the forward speed a square may have, given what the laser sees."""
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from warmup_project.control.clearance import ClearanceLimit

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
