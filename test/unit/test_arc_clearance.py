"""ArcClearance (control/arc_clearance.py): the path follower's command, steered off what the
laser sees where the planner's grid is too coarse to keep the evaluator's 0.05 m."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.arc_clearance import WANT_M, ArcClearance, arc_positions
from warmup_project.geometry import to_local_array

R = neato.ROBOT_RADIUS_M


def drive(posts_xy, guard, linear_mps=0.2, duration_s=8.0, dt_s=0.05):
    """A round robot from the origin along +x, commanded straight on (as pure pursuit would
    down a straight path), each command through guard (None: as given); returns the smallest
    gap between its body and the posts, and where it got to (x, y)."""
    x = y = yaw = 0.0
    posts = np.asarray(posts_xy, dtype=float)
    smallest = math.inf
    for _ in range(int(duration_s / dt_s)):
        v, w = linear_mps, 0.0
        if guard is not None:
            v, w = guard.compute(to_local_array((x, y, yaw), posts), v, w)
        x += v * math.cos(yaw) * dt_s
        y += v * math.sin(yaw) * dt_s
        yaw += w * dt_s
        smallest = min(smallest, float(np.min(np.hypot(posts[:, 0] - x, posts[:, 1] - y))) - R)
    return smallest, x, y


def test_arcs_start_at_the_origin_along_x_and_curve_to_the_side_of_the_turn():
    t = np.array([0.5, 1.0])
    assert arc_positions(0.2, 0.0, t) == pytest.approx(np.array([(0.1, 0.0), (0.2, 0.0)]))
    left = arc_positions(0.2, 0.5, t)
    assert np.all(left[:, 1] > 0.0) and np.hypot(*left[-1]) < 0.2     # a chord of the arc
    assert arc_positions(0.2, -0.5, t)[:, 1] == pytest.approx(-left[:, 1])


def test_in_open_space_the_command_is_left_as_it_is():
    guard = ArcClearance()
    assert guard.compute(np.array([(3.0, 0.0), (0.0, 2.0)]), 0.25, 0.1) == (0.25, 0.1)
    assert guard.compute(np.zeros((0, 2)), 0.25, -0.3) == (0.25, -0.3)


def test_a_gap_off_the_path_by_3_cm_is_driven_down_its_middle():
    # two posts 1 m ahead whose gap leaves the body 0.055 m a side, its middle 3 cm left
    gap_m, middle_m = 2.0 * R + 2.0 * 0.055, 0.03
    posts = [(1.0, middle_m + gap_m / 2.0), (1.0, middle_m - gap_m / 2.0)]
    assert drive(posts, None)[0] == pytest.approx(0.025, abs=1e-3)  # straight on: 2.5 cm
    gap, x, _ = drive(posts, ArcClearance())
    assert gap > 0.045 and x > 1.2                  # through the gap, down its middle


def test_a_point_already_too_near_beside_is_steered_away_from_and_passed_slower():
    guard = ArcClearance()
    beside = np.array([(0.05, -(R + 0.02)), (0.15, -(R + 0.02)), (0.25, -(R + 0.02))])
    v, w = guard.compute(beside, 0.25, 0.0)
    assert w > 0.0 and 0.0 < v < 0.25 and guard.clearance_m < WANT_M
    # driven on, it moves off them to the left (straight on, it stays 0.02 m off them)
    _, x, y = drive(beside, ArcClearance(), duration_s=3.0)
    assert drive(beside, None, duration_s=3.0)[2] == 0.0 and y > 0.02 and x > 0.3


def test_turning_on_the_spot_and_reversing_are_not_steered_and_bad_numbers_stop():
    guard = ArcClearance()
    wall = np.array([(0.2, y) for y in np.linspace(-0.5, 0.5, 21)])
    assert guard.compute(wall, 0.0, 1.0) == (0.0, 1.0)
    assert guard.compute(wall, -0.1, 0.0) == (-0.1, 0.0)
    assert guard.compute(wall, float('nan'), 0.0) == (0.0, 0.0)
    assert guard.compute(wall, 0.2, float('inf')) == (0.0, 0.0)
    v, w = guard.compute(np.array([(0.4, 0.0), (float('nan'), 0.1)]), 0.2, 0.0)
    assert math.isfinite(v) and math.isfinite(w)


def test_contact_ahead_on_every_arc_stops_the_robot_and_turns_it_on_the_spot():
    wall = np.array([(R + 0.03, y) for y in np.linspace(-0.6, 0.6, 61)])      # 3 cm ahead
    v, w = ArcClearance().compute(wall, 0.25, 0.0)
    assert v == 0.0 and w != 0.0
    near = np.array([(R + 0.2, y) for y in np.linspace(-0.6, 0.6, 61)])       # 0.2 m ahead:
    v, w = ArcClearance().compute(near, 0.25, 0.0)                            # met later
    assert 0.0 < v < 0.25


def test_points_of_the_wrong_shape_stop_the_robot():
    assert ArcClearance().compute(np.zeros(5), 0.2, 0.0) == (0.0, 0.0)
    assert ArcClearance().compute(np.zeros((4, 3)), 0.2, 0.0) == (0.0, 0.0)


def test_bad_settings_are_refused():
    with pytest.raises(ValueError):
        ArcClearance(want_m=0.0)
    with pytest.raises(ValueError):
        ArcClearance(candidates=4)
    with pytest.raises(ValueError):
        ArcClearance(step_s=2.0, horizon_s=1.0)
