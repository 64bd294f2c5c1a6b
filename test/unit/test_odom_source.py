"""perception.odometry.OdomSourceFilter: only this robot's /odom reaches the tracker."""
import math

from warmup_project.geometry import Pose2D
from warmup_project.perception.odometry import OdomSourceFilter

DT = 0.05                      # a 20 Hz odometry, as the 2017 recordings


def ours(k):
    return Pose2D(0.2 * k * DT, 0.0, 0.0)          # driving at 0.2 m/s


def theirs(k):
    return Pose2D(3.0 + 0.1 * k * DT, -2.0, 1.0)   # another robot, elsewhere in its own odom


def test_another_robots_odometry_interleaved_with_ours_is_dropped():
    f = OdomSourceFilter()
    accepted = []
    for k in range(100):
        t = k * DT
        if f.accept(t, ours(k), 'base_link', 'odom'):
            accepted.append(('ours', k))
        # the other robot publishes on the same topic, a little later, at the same rate
        if f.accept(t + DT / 2, theirs(k), 'base_link', 'odom'):
            accepted.append(('theirs', k))
    assert [who for who, _ in accepted] == ['ours'] * 100
    assert f.rejected == 100


def test_another_robots_bursts_at_a_higher_rate_are_dropped_too():
    f = OdomSourceFilter()
    for k in range(40):
        t = k * 3 * DT                              # ours at about 7 Hz (2018)
        assert f.accept(t, Pose2D(0.1 * t, 0.0, 0.0))
        for j in (1, 2):                            # theirs twice in between
            assert not f.accept(t + j * DT, Pose2D(5.0, 5.0 + 0.1 * t, 0.0))


def test_frames_other_than_the_odometrys_are_dropped():
    f = OdomSourceFilter()
    assert f.accept(0.0, ours(0), 'base_link', 'odom')
    assert not f.accept(DT, ours(1), 'robot2/base_link', 'odom')
    assert not f.accept(DT, ours(1), 'base_link', 'robot2/odom')
    assert f.accept(2 * DT, ours(2), '/base_link', '/odom')       # a leading slash is fine
    assert f.accept(3 * DT, ours(3), 'base_footprint', '')        # the 2020 Gazebo's, or empty
    assert not f.accept(4 * DT, Pose2D(math.nan, 0.0, 0.0))


def test_a_reset_of_our_odometry_is_accepted_once_it_goes_on():
    f = OdomSourceFilter()
    for k in range(10):
        assert f.accept(k * DT, ours(k))
    # reset_odom: the pose starts again from (0, 0) and goes on from there; nothing continues
    # the old timeline, so after SOURCE_CONFIRM_S the new one is ours
    results = [f.accept((10 + k) * DT, Pose2D(0.2 * k * DT, 0.0, 0.0)) for k in range(20)]
    assert not results[0]
    assert all(results[12:])


def test_time_going_backwards_starts_afresh():
    f = OdomSourceFilter()
    assert f.accept(5.0, theirs(0))
    assert f.accept(1.0, ours(0))                   # a replay restarted
    assert f.accept(1.0 + DT, ours(1))
