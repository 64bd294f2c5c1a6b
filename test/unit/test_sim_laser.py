"""The laser: the Neato's beam convention, exact ranges, the 0.20 m blind zone, noise and seeds."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import Pose2D
from warmup_project.sim.laser import Laser
from warmup_project.sim.world import World

ROOM = [(-2, -2, 2, -2), (2, -2, 2, 2), (2, 2, -2, 2), (-2, 2, -2, -2)]
LASER_BACK_M = -neato.LASER_X_M      # the laser sits this far behind the centre


def exact(no_return=0.0):
    return Laser(noise=False, no_return=no_return)


@pytest.mark.parametrize('index, x, y', [(0, 1.0, 0.0), (90, 0.0, 1.0), (180, -1.0, 0.0),
                                         (270, 0.0, -1.0)])
def test_index_is_degrees_ccw_from_the_front(index, x, y):
    """A post 1 m from the laser in direction (x, y) of base_link reads at that index."""
    world = World([], [(x - LASER_BACK_M, y, 0.05)])
    ranges = exact().scan(world, Pose2D(0.0, 0.0, 0.0))
    assert len(ranges) == neato.SCAN_BEAMS
    hits = np.flatnonzero(ranges[:360] > 0)
    assert index in hits
    assert all(min(abs(h - index), 360 - abs(h - index)) <= 5 for h in hits)


def test_ranges_are_from_the_laser_and_the_last_repeats_the_first():
    world = World(ROOM)
    robot = Pose2D(0.3, -0.2, 0.7)
    ranges = exact().scan(world, robot)
    assert ranges[360] == ranges[0]
    # front beam: from the laser (behind the centre) along the heading to the walls
    lx = robot.x - LASER_BACK_M * math.cos(robot.yaw)
    ly = robot.y - LASER_BACK_M * math.sin(robot.yaw)
    c, s = math.cos(robot.yaw), math.sin(robot.yaw)
    expected = min((2 - lx) / c, (2 - ly) / s)
    assert ranges[0] == pytest.approx(expected, abs=1e-9)
    assert np.all(ranges > 0)     # every wall in range returns without noise


def test_nothing_nearer_than_20_cm_and_nothing_beyond_range():
    world = World([], [(-0.25, 0.0, 0.05)])   # 0.1016 - 0.25 -> 0.1 m behind the laser
    ranges = exact().scan(world, Pose2D(0.0, 0.0, 0.0))
    assert np.all(ranges == 0.0)
    far = World([(6.0, -10.0, 6.0, 10.0)])
    assert np.all(exact().scan(far, Pose2D(0, 0, 0)) == 0.0)
    assert np.all(np.isinf(exact(math.inf).scan(far, Pose2D(0, 0, 0))))


def test_noise_is_seeded_small_and_drops_beams():
    world = World(ROOM)
    a = Laser(np.random.default_rng(5)).scan(world, Pose2D(0, 0, 0))
    b = Laser(np.random.default_rng(5)).scan(world, Pose2D(0, 0, 0))
    c = Laser(np.random.default_rng(6)).scan(world, Pose2D(0, 0, 0))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    truth = exact().scan(world, Pose2D(0, 0, 0))
    kept = a > 0
    assert 0.1 < kept.mean() < 0.6
    assert np.abs(a[kept] - truth[kept]).max() < 0.03
    assert np.allclose(a[kept] * 1000, np.round(a[kept] * 1000))   # 1 mm steps like the driver


def test_legs_are_seen():
    world = World(ROOM)
    legs = np.array([[1.0, 0.2, 0.06], [1.0, -0.2, 0.06]])
    ranges = exact().scan(world, Pose2D(0, 0, 0), legs)
    assert ranges[0] > 1.8            # between the legs: the wall
    left = ranges[8:16]
    assert left.min() == pytest.approx(math.hypot(1.0 + LASER_BACK_M, 0.2) - 0.06, abs=0.01)
