"""control/detour.py: the heading nearest the person's bearing along which the way is free."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.clearance import sweep_ahead_m
from warmup_project.control.detour import Detour
from warmup_project.geometry import rotate_array


def post(x, y, r=0.1, n=24):
    """The points of a round post (a chair leg, a bin) at (x, y), base_link."""
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    return np.column_stack((x + r * np.cos(a), y + r * np.sin(a)))


def way_free(points, heading, reach_m, radius_m):
    return sweep_ahead_m(rotate_array(-heading, points), radius_m) >= reach_m


def test_with_nothing_in_the_way_the_bearing_is_kept():
    detour = Detour(neato.ROBOT_RADIUS_M)
    assert detour.compute(np.zeros((0, 2)), 0.3, 1.5) == 0.3
    beside = post(0.6, 0.7)                              # off the way to a person dead ahead
    assert detour.compute(beside, 0.0, 1.5) == 0.0


def test_a_post_between_robot_and_person_is_passed_by_the_nearest_free_heading():
    detour = Detour(neato.ROBOT_RADIUS_M)
    chair = post(0.5, 0.05)                              # a little left of the way
    heading = detour.compute(chair, 0.0, 1.6)
    assert heading is not None and heading != 0.0
    radius = neato.ROBOT_RADIUS_M + 0.03
    assert way_free(chair, heading, 0.8, radius)        # free where it steers...
    nearer = heading - math.copysign(math.radians(10.0), heading)
    assert not way_free(chair, nearer, 0.8, radius)     # ...and no nearer heading is
    assert abs(heading) <= math.radians(90.0)


def test_of_two_free_sides_the_last_detours_side_is_kept():
    detour = Detour(neato.ROBOT_RADIUS_M)
    first = detour.compute(post(0.5, 0.08), 0.0, 1.6)   # left of the way: round its right
    assert first < 0.0
    # now dead ahead: both sides are as near; the robot does not swing to the other one
    assert detour.compute(post(0.5, 0.0), 0.0, 1.6) < 0.0


def test_no_free_heading_gives_none_and_a_close_person_needs_no_way():
    detour = Detour(neato.ROBOT_RADIUS_M)
    wall = np.column_stack((np.linspace(-0.05, 0.5, 60), np.full(60, 0.0)))
    across = np.vstack([np.column_stack((np.full(80, 0.4), np.linspace(-0.5, 0.5, 80))),
                        np.column_stack((np.linspace(-0.3, 0.4, 30), np.full(30, 0.5))),
                        np.column_stack((np.linspace(-0.3, 0.4, 30), np.full(30, -0.5)))])
    assert detour.compute(across, 0.0, 2.0) is None     # in a bay: a wall across and beside
    assert detour.compute(across, 0.0, 0.5) == 0.0      # the person is nearer than the wall
    assert detour.compute(wall, 0.0, 0.25) == 0.0       # nearer than person_clear_m: nothing


def test_bad_numbers_give_none_and_bad_settings_are_refused():
    detour = Detour(neato.ROBOT_RADIUS_M)
    assert detour.compute(np.zeros((0, 2)), float('nan'), 1.0) is None
    assert detour.compute(np.zeros((0, 2)), 0.0, float('inf')) is None
    pts = np.array([[0.5, 0.0], [float('nan'), 0.0]])
    assert detour.compute(pts, 0.0, 1.5) not in (None, 0.0)   # the NaN point is left out
    with pytest.raises(ValueError):
        Detour(neato.ROBOT_RADIUS_M, reach_m=0.0)
    with pytest.raises(ValueError):
        Detour(neato.ROBOT_RADIUS_M, step_rad=-0.1)
