"""Pure pursuit (control/pursuit.py): the command that follows a path, and the point it pursues."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.pursuit import PurePursuit, lookahead_point

STRAIGHT = np.column_stack((np.linspace(0.0, 3.0, 61), np.zeros(61)))
NAN = float('nan')


def test_on_a_straight_path_the_robot_drives_straight_at_full_speed():
    pursuit = PurePursuit(lookahead_m=0.4)
    v, w = pursuit.compute(STRAIGHT, (0.0, 0.0, 0.0))
    assert v == pytest.approx(neato.MAX_LINEAR_MPS) and w == pytest.approx(0.0, abs=1e-12)
    assert pursuit.lookahead_xy == pytest.approx((0.4, 0.0))
    v, w = pursuit.compute(STRAIGHT, (1.0, 0.0, 0.0))
    assert pursuit.lookahead_xy == pytest.approx((1.4, 0.0)) and w == pytest.approx(0.0)


def test_the_lookahead_point_is_measured_along_the_path_from_the_nearest_point():
    corner = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)])
    point, remaining = lookahead_point(corner, (0.8, -0.1), 0.5)
    assert point == pytest.approx((1.0, 0.3)) and remaining == pytest.approx(1.2)
    point, remaining = lookahead_point(corner, (1.1, 0.9), 0.5)
    assert point == pytest.approx((1.0, 1.0)) and remaining == pytest.approx(0.1)
    assert lookahead_point([(2.0, 1.0)], (0.0, 0.0), 0.5)[0] == pytest.approx((2.0, 1.0))


@pytest.mark.parametrize('side', [1.0, -1.0])
def test_a_path_to_the_left_turns_left_and_to_the_right_turns_right(side):
    path = STRAIGHT + (0.0, side * 0.3)
    v, w = PurePursuit().compute(path, (0.0, 0.0, 0.0))
    assert v > 0.0 and math.copysign(1.0, w) == side
    rotated = PurePursuit().compute(path, (0.0, 0.0, -side * 0.5))   # already heading away
    assert math.copysign(1.0, rotated[1]) == side and abs(rotated[1]) > abs(w)


def test_the_curvature_is_that_of_the_arc_through_the_lookahead_point():
    pursuit = PurePursuit(lookahead_m=0.5, max_angular_radps=100.0, curve_slow_m=0.0)
    path = np.array([(0.0, 0.0), (0.3, 0.4), (0.6, 0.8)])
    v, w = pursuit.compute(path, (0.0, 0.0, 0.0))
    assert pursuit.lookahead_xy == pytest.approx((0.3, 0.4))
    assert w / v == pytest.approx(2.0 * 0.4 / 0.5 ** 2)


@pytest.mark.parametrize('behind', [(-1.0, 0.1), (-1.0, -0.1), (0.1, 1.0)])
def test_the_robot_turns_on_the_spot_when_the_path_is_behind_or_beside_it(behind):
    path = np.array([(0.0, 0.0), behind])
    pursuit = PurePursuit()
    v, w = pursuit.compute(path, (0.0, 0.0, 0.0))
    assert v == 0.0 and abs(w) > 0.0
    assert math.copysign(1.0, w) == math.copysign(1.0, behind[1])


def test_it_slows_near_the_end_and_stops_there():
    pursuit = PurePursuit(slow_radius_m=0.5, goal_tolerance_m=0.05)
    far = pursuit.compute(STRAIGHT, (1.0, 0.0, 0.0))[0]
    near = pursuit.compute(STRAIGHT, (2.8, 0.0, 0.0))[0]
    nearer = pursuit.compute(STRAIGHT, (2.9, 0.0, 0.0))[0]
    assert far > near > nearer > 0.0
    assert nearer >= pursuit.min_linear_mps
    assert not pursuit.arrived
    assert pursuit.compute(STRAIGHT, (2.97, 0.01, 0.3)) == (0.0, 0.0) and pursuit.arrived


def test_it_slows_in_a_sharp_curve():
    gentle = np.array([(0.0, 0.0), (0.4, 0.05), (3.0, 0.3)])
    sharp = np.array([(0.0, 0.0), (0.2, 0.25), (0.2, 3.0)])
    v_gentle = PurePursuit().compute(gentle, (0.0, 0.0, 0.0))[0]
    v_sharp = PurePursuit().compute(sharp, (0.0, 0.0, 0.0))[0]
    assert v_sharp < 0.6 * v_gentle


def test_the_turn_rate_never_exceeds_the_limit():
    rng = np.random.RandomState(7)
    for max_w in (neato.MAX_ANGULAR_RADPS, 1.0, 0.3):
        pursuit = PurePursuit(max_angular_radps=max_w)
        for _ in range(300):
            path = np.cumsum(rng.uniform(-0.3, 0.3, size=(rng.randint(1, 12), 2)), axis=0)
            pose = tuple(rng.uniform(-1.0, 1.0, 2)) + (rng.uniform(-math.pi, math.pi),)
            v, w = pursuit.compute(path, pose)
            assert abs(w) <= max_w + 1e-9
            l_mps, r_mps = neato.wheel_speeds(v, w)
            assert max(abs(l_mps), abs(r_mps)) <= neato.MAX_WHEEL_MPS + 1e-9
            assert v >= 0.0 and math.isfinite(v) and math.isfinite(w)


@pytest.mark.parametrize('pose, path', [
    ((NAN, 0.0, 0.0), STRAIGHT),
    ((0.0, 0.0, float('inf')), STRAIGHT),
    ((0.0, 0.0, 0.0), np.array([(0.0, 0.0), (NAN, 1.0)])),
    ((0.0, 0.0, 0.0), np.zeros((0, 2))),
    ((0.0, 0.0, 0.0), None),
])
def test_bad_input_gives_a_stop_never_a_nan(pose, path):
    pursuit = PurePursuit()
    assert pursuit.compute(path, pose) == (0.0, 0.0)
    assert pursuit.lookahead_xy is None and not pursuit.arrived
