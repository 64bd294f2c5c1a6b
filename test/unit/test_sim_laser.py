"""The laser: the Neato's beam convention, exact ranges, the 0.20 m blind zone, noise and seeds."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import Pose2D
from warmup_project.sim.laser import Laser
from warmup_project.world_geometry import World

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


# --- persistent dropouts, stale repeats, the models --------------------------------------------

def missing(ranges):
    return ~(np.isfinite(ranges[:360]) & (ranges[:360] > 0.0))


def test_a_still_robot_misses_the_same_beams_scan_after_scan():
    world = World(ROOM)
    laser = Laser(np.random.default_rng(3))
    masks = np.array([missing(laser.scan(world, Pose2D(0.3, -0.2, 0.4))) for _ in range(20)])
    persistence = (masks[:-1] & masks[1:]).sum() / masks[:-1].sum()
    assert persistence > 0.95                      # the recordings: 0.99
    assert 0.2 < masks.mean() < 0.95               # and there are missing beams to persist


def test_missing_beams_stay_on_the_same_surface_points_as_the_robot_turns():
    """Turned by 20 degrees on the spot, the laser (0.10 m behind the centre) sees the walls
    from nearly the same place: the missing stretches of wall are the same ones."""
    world = World(ROOM)
    laser = Laser(np.random.default_rng(4))
    turn_deg = 20
    a = missing(laser.scan(world, Pose2D(0.0, 0.0, 0.0)))
    b = missing(laser.scan(world, Pose2D(0.0, 0.0, math.radians(turn_deg))))
    # beam i of the turned robot looks where beam i + turn_deg of the first one looked
    same = np.mean(np.roll(a, -turn_deg) == b)
    independent = Laser(np.random.default_rng(5))
    c = missing(independent.scan(world, Pose2D(0.0, 0.0, math.radians(turn_deg))))
    assert same > 0.8
    assert same > np.mean(np.roll(a, -turn_deg) == c) + 0.1


def test_the_per_scan_model_draws_dropouts_afresh():
    world = World(ROOM)
    laser = Laser(np.random.default_rng(3), dropouts='per_scan')
    masks = np.array([missing(laser.scan(world, Pose2D(0.3, -0.2, 0.4))) for _ in range(20)])
    persistence = (masks[:-1] & masks[1:]).sum() / masks[:-1].sum()
    assert persistence < 0.9


def test_stale_repeats_resend_the_previous_value_exactly():
    world = World(ROOM)
    laser = Laser(np.random.default_rng(6), stale_repeat=0.66)
    scans = np.array([laser.scan(world, Pose2D(0.0, 0.0, 0.0)) for _ in range(40)])
    both = (scans[1:, :360] > 0) & (scans[:-1, :360] > 0)
    equal = both & (scans[1:, :360] == scans[:-1, :360])
    assert equal.sum() / both.sum() == pytest.approx(0.66, abs=0.08)
    fresh = Laser(np.random.default_rng(6))
    scans = np.array([fresh.scan(world, Pose2D(0.0, 0.0, 0.0)) for _ in range(40)])
    both = (scans[1:, :360] > 0) & (scans[:-1, :360] > 0)
    assert (both & (scans[1:, :360] == scans[:-1, :360])).sum() / both.sum() < 0.3


def test_no_dropouts_every_beam_in_range_returns_with_noise():
    world = World(ROOM)
    laser = Laser(np.random.default_rng(7), dropouts='none', no_return=math.inf,
                  range_noise_sigma_m=0.01, range_resolution_m=0.0)
    ranges = laser.scan(world, Pose2D(0.0, 0.0, 0.0))
    truth = exact().scan(world, Pose2D(0.0, 0.0, 0.0))
    assert np.all(np.isfinite(ranges))
    error = ranges - truth
    assert 0.005 < np.std(error) < 0.02
    assert not np.allclose(ranges * 1000, np.round(ranges * 1000))     # not rounded to 1 mm


def test_close_legs_give_about_half_their_beams():
    """The recordings' labelled person at 0.3 to 0.6 m: about half of the beams it subtends."""
    laser = Laser(np.random.default_rng(8))
    legs = np.array([[0.45, 0.1, 0.06], [0.45, -0.15, 0.06]])
    counts = []
    for _ in range(50):
        ranges = laser.scan(World(), Pose2D(0.0, 0.0, 0.0), legs)
        counts.append(np.count_nonzero(ranges[:360] > 0))
    subtended = np.count_nonzero(exact().scan(World(), Pose2D(0.0, 0.0, 0.0), legs)[:360] > 0)
    assert 0.3 * subtended < np.median(counts) < 0.7 * subtended
    few = Laser(np.random.default_rng(8), leg_return_p=0.1)
    ranges = few.scan(World(), Pose2D(0.0, 0.0, 0.0), legs)
    assert np.count_nonzero(ranges[:360] > 0) < 0.3 * subtended


@pytest.mark.parametrize('dropouts', ['surface', 'per_scan'])
def test_a_person_standing_1_m_away_is_seen_in_almost_every_scan(dropouts):
    """The labelled recordings: at 0.7 to 1.1 m the person has no return within 0.3 m of
    their centre in 6 % of the scans. The per-scan model's runs of missing beams, drawn over
    the legs as over a wall, hid them in 43 %."""
    laser = Laser(np.random.default_rng(9), dropouts=dropouts)
    legs = np.array([[1.0, 0.125, 0.06], [1.0, -0.125, 0.06]])
    unseen = sum(np.count_nonzero(laser.scan(World(), Pose2D(0.0, 0.0, 0.0), legs)[:360] > 0)
                 == 0 for _ in range(200))
    assert unseen <= 0.06 * 200


@pytest.mark.parametrize('kwargs', [{'dropouts': 'sometimes'}, {'stale_repeat': 1.5},
                                    {'leg_return_p': -0.1}, {'range_noise_sigma_m': -1.0}])
def test_bad_keyword_arguments_are_refused(kwargs):
    with pytest.raises(ValueError):
        Laser(**kwargs)


def test_gazebo_profile_laser_returns_every_beam_in_range_and_inf_beyond():
    from warmup_project.sim import profiles
    gazebo = profiles.profile('gazebo')
    laser = profiles.make_laser(gazebo, np.random.default_rng(9))
    world = World([(-2, -2, 2, -2), (2, -2, 2, 2), (2, 2, -2, 2)])     # open on the -x side
    ranges = laser.scan(world, Pose2D(0.0, 0.0, 0.0))
    truth = exact().scan(world, Pose2D(0.0, 0.0, 0.0))
    hit = truth > 0
    assert np.all(np.isfinite(ranges[hit]))                 # a return on every beam that hits
    assert np.all(np.isinf(ranges[~hit]))                   # +inf where nothing is in range
    assert np.std(ranges[hit] - truth[hit]) == pytest.approx(profiles.GAZEBO_RANGE_NOISE_SIGMA_M,
                                                             rel=0.3)
    neato_laser = profiles.make_laser(profiles.profile('neato'), np.random.default_rng(9))
    assert np.mean(neato_laser.scan(world, Pose2D(0.0, 0.0, 0.0))[hit] > 0) < 0.7
    with pytest.raises(ValueError):
        profiles.profile('stage')


def test_a_post_is_never_hidden_on_a_whole_approach():
    """Dark stretches persist, but a round post shows a lit part and nothing near stays dark:
    driving at a post from any side, the laser sees it before the bumper is 0.2 m from it."""
    from warmup_project.sim.laser import DIM_REACH_MIN_M
    post = (0.0, 0.0, 0.15)
    world = World([], [post])
    for seed in range(5):
        laser = Laser(np.random.default_rng(seed))
        for side in np.linspace(0.0, 2.0 * math.pi, 16, endpoint=False):
            seen = False
            for gap in np.arange(1.5, 0.2, -0.05):       # bumper to post surface, m
                centre = post[2] + neato.ROBOT_RADIUS_M + gap
                pose = Pose2D(centre * math.cos(side), centre * math.sin(side), side + math.pi)
                seen = seen or np.any(laser.scan(world, pose)[:360] > 0)
            assert seen, 'seed %d, side %.2f rad' % (seed, side)
    assert DIM_REACH_MIN_M - LASER_BACK_M - neato.ROBOT_RADIUS_M > 0.15
