"""control.square_fit: the square is planned in a quadrant the laser sees free."""
import math

import numpy as np
import pytest

from warmup_project.control.square_fit import fit_offset, points_in_band, polygon

R = 0.165
HALF_PI = 0.5 * math.pi


def person_at(x, y):
    """Two legs' worth of points around (x, y) in base_link."""
    a = np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False)
    return np.vstack([np.c_[cx + 0.06 * np.cos(a), y + 0.06 * np.sin(a)]
                      for cx in (x - 0.12, x + 0.12)])


def test_nothing_seen_keeps_the_square_straight_on():
    assert fit_offset(np.zeros((0, 2)), 1.0, 4, 1.0, R) == 0.0
    assert fit_offset([(5.0, 5.0), (float('nan'), 0.0)], 1.0, 4, 1.0, R) == 0.0


def test_a_person_ahead_puts_a_left_square_behind_to_the_left():
    # the person followed, 0.8 m ahead: both squares ahead use the first metre straight on
    offset = fit_offset(person_at(0.8, 0.0), 1.0, 4, 1.0, R)
    assert offset == pytest.approx(HALF_PI)      # first side to the left, then back
    corners = polygon(1.0, 4, 1.0, offset)
    assert np.all(corners[:, 0] <= 1e-9)         # all of it behind the start


def test_a_wall_on_the_left_gives_the_square_ahead_to_the_right():
    wall = [(x, 0.5) for x in np.arange(-2.0, 2.0, 0.02)]
    assert fit_offset(wall, 1.0, 4, 1.0, R) == pytest.approx(-HALF_PI)
    # turning right, the configured square lies ahead to the right already
    assert fit_offset(wall, 1.0, 4, -1.0, R) == 0.0


def test_a_leg_against_the_front_puts_the_square_behind():
    # the leg that pressed the bumper: the squares ahead run into it (first side or last)
    a = np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False)
    leg = np.c_[R + 0.06 + 0.06 * np.cos(a), 0.06 * np.sin(a)]
    offset = fit_offset(leg, 1.0, 4, 1.0, R)
    assert offset == pytest.approx(HALF_PI)
    assert np.all(polygon(1.0, 4, 1.0, offset)[:, 0] <= 1e-9)
    # against the back: the squares behind run into it, the configured one ahead is free
    assert fit_offset(leg * (-1.0, 1.0), 1.0, 4, 1.0, R) == 0.0


def test_boxed_in_the_fewest_points_win():
    ring = np.array([(1.2 * math.cos(a), 1.2 * math.sin(a))
                     for a in np.linspace(0.0, 2.0 * math.pi, 360, endpoint=False)])
    ahead_left = ring[(ring[:, 0] > 0) & (ring[:, 1] > 0)]
    rest = ring[~((ring[:, 0] > 0) & (ring[:, 1] > 0))][::3]    # sparser elsewhere
    offset = fit_offset(np.vstack([ahead_left, rest]), 1.0, 4, 1.0, R)
    assert offset != 0.0
    counts = {o: points_in_band(np.vstack([ahead_left, rest]), polygon(1.0, 4, 1.0, o), R + 0.03)
              for o in (0.0, -HALF_PI, HALF_PI, math.pi)}
    assert counts[offset] == min(counts.values())
