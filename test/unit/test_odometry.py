"""OdomContinuity: spikes dropped, resets absorbed, ordinary motion passed through; PoseHistory."""
import math

import pytest
from hypothesis import given, strategies as st

from warmup_project.geometry import Pose2D
from warmup_project.perception.odometry import OdomContinuity, PoseHistory

DT = 0.05


def drive(odom, start_t, poses):
    return [odom.update(start_t + DT * i, p) for i, p in enumerate(poses)]


def straight(x0, n, v=0.3, y=0.0, yaw=0.0):
    return [Pose2D(x0 + v * DT * i, y, yaw) for i in range(n)]


def test_ordinary_motion_is_passed_through():
    odom = OdomContinuity()
    out = drive(odom, 0.0, straight(2.0, 20))
    assert all(abs(o.x - p.x) < 1e-12 for o, p in zip(out, straight(2.0, 20)))


def test_a_spike_is_dropped():
    odom = OdomContinuity()
    poses = straight(0.0, 10)
    poses[5] = Pose2D(poses[5].x + 0.12, poses[5].y, 0.0)      # 12 cm in one message
    out = drive(odom, 0.0, poses)
    assert out[5] is None
    assert abs(out[6].x - poses[6].x) < 1e-12
    assert odom.spikes == 1 and odom.resets == 0


def test_a_reset_is_absorbed_and_the_pose_carries_on():
    odom = OdomContinuity()
    before = drive(odom, 0.0, straight(1.0, 10, yaw=0.5))
    # reset_odom: the pose jumps to zero, then carries on from there
    after = drive(odom, 10 * DT, [Pose2D(0.015 * i, 0.0, 0.0) for i in range(10)])
    assert after[0] is None and after[1] is None
    assert odom.resets == 1
    last = before[-1]
    resumed = [p for p in after if p is not None]
    # the continuous pose goes on from where it was, along the old heading
    assert math.hypot(resumed[0].x - last.x, resumed[0].y - last.y) < 0.05
    assert abs(resumed[0].yaw - 0.5) < 1e-9
    step = math.hypot(resumed[-1].x - resumed[0].x, resumed[-1].y - resumed[0].y)
    assert abs(step - 0.015 * (len(resumed) - 1)) < 1e-9


@pytest.mark.parametrize('every', [1, 3, 4, 8])
def test_a_reset_is_absorbed_when_few_messages_come(every):
    # the Noetic driver's odometry at 5 Hz, or a busy node given every 4th 20 Hz message: a
    # robot driving at 0.3 m/s moves 6 cm between two (more than the fixed 5 cm agreement of
    # before); the reset (1.5 m back) must still be absorbed, not swallowed as motion once
    # enough time has passed
    odom = OdomContinuity()
    worst = 0.0
    for i in range(0, 300, every):
        t = DT * i
        true_x = 0.3 * t
        out = odom.update(t, Pose2D(true_x - (1.5 if t >= 5.0 else 0.0), 0.0, 0.0))
        if out is not None:
            worst = max(worst, abs(out.x - true_x))
    assert odom.resets == 1 and odom.spikes == 0
    assert worst < 0.02


@pytest.mark.parametrize('dt_s, off_rad', [(0.05, 1.0), (0.2, 2.0)])
def test_a_heading_spike_is_dropped_not_taken_as_a_reset(dt_s, off_rad):
    odom = OdomContinuity()
    poses = [Pose2D(0.3 * dt_s * i, 0.0, 0.0) for i in range(10)]
    poses[5] = Pose2D(poses[5].x, 0.0, off_rad)   # the heading alone off, once (faster than
                                                  # MAX_TURN_RADPS could turn it)
    out = [odom.update(dt_s * i, p) for i, p in enumerate(poses)]
    assert odom.spikes == 1 and odom.resets == 0
    assert out[-1].yaw == 0.0


def test_a_spike_then_a_silence_is_no_reset():
    odom = OdomContinuity()
    drive(odom, 0.0, straight(0.0, 10))
    assert odom.update(0.5, Pose2D(1.35, 0.0, 0.0)) is None        # 1.2 m off, once
    out = drive(odom, 1.7, straight(0.51, 5))                      # 1.2 s later, on course
    assert odom.resets == 0 and abs(out[-1].x - (0.51 + 4 * 0.3 * DT)) < 1e-9


def test_a_spike_repeated_with_its_stamp_is_no_reset():
    odom = OdomContinuity()
    drive(odom, 0.0, straight(0.0, 10))
    for _ in range(3):                  # a driver repeating the same message
        assert odom.update(0.5, Pose2D(0.5, 0.3, 0.0)) is None
    out = drive(odom, 0.55, straight(0.165, 5))
    assert odom.resets == 0 and abs(out[-1].x - (0.165 + 4 * 0.3 * DT)) < 1e-9


def test_time_going_backwards_starts_afresh():
    odom = OdomContinuity()
    drive(odom, 5.0, straight(0.0, 5))
    assert odom.update(0.0, Pose2D(3.0, 3.0, 0.0)) == Pose2D(3.0, 3.0, 0.0)


@given(st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100), st.floats(-4, 4)),
                min_size=1, max_size=40))
def test_any_pose_stream_gives_finite_poses_or_none(raw):
    odom = OdomContinuity()
    for i, p in enumerate(raw):
        out = odom.update(DT * i, p)
        assert out is None or all(math.isfinite(v) for v in out)


# --- PoseHistory: the pose at a scan's stamp -------------------------------------------------

def test_history_interpolates_between_the_poses_around_a_stamp():
    h = PoseHistory()
    assert h.at(1.0) is None
    h.add(1.00, Pose2D(0.00, 0.0, 0.0))
    h.add(1.05, Pose2D(0.01, 0.0, 0.1))
    h.add(1.10, Pose2D(0.02, 0.0, 0.2))
    p = h.at(1.075)
    assert abs(p.x - 0.015) < 1e-9 and abs(p.yaw - 0.15) < 1e-9
    assert tuple(h.at(1.05)) == pytest.approx((0.01, 0.0, 0.1))
    assert h.at(2.0) == Pose2D(0.02, 0.0, 0.2)        # after the newest: the newest
    assert h.at(0.0) == Pose2D(0.02, 0.0, 0.2)        # no stamp: the newest
    assert h.at(0.5) == Pose2D(0.02, 0.0, 0.2)        # before the history: another timeline


def test_history_turns_the_short_way_across_pi_and_forgets_old_poses():
    h = PoseHistory(keep_s=1.0)
    h.add(0.0, Pose2D(0.0, 0.0, math.pi - 0.1))
    h.add(0.1, Pose2D(0.0, 0.0, -math.pi + 0.1))
    assert abs(abs(h.at(0.05).yaw) - math.pi) < 1e-9
    for i in range(2, 40):
        h.add(0.1 * i, Pose2D(0.0, 0.0, 0.0))
    assert h.poses[0][0] >= 3.9 - 1.0 - 1e-9
    h.add(0.5, Pose2D(1.0, 0.0, 0.0))                 # time went backwards
    assert h.poses == [(0.5, Pose2D(1.0, 0.0, 0.0))]


@given(st.lists(st.tuples(st.floats(0.0, 100.0), st.floats(-10, 10), st.floats(-10, 10),
                          st.floats(-math.pi, math.pi)), max_size=20),
       st.floats(-1.0, 120.0))
def test_history_gives_a_finite_pose_from_its_own(poses, stamp_s):
    h = PoseHistory()
    for t, x, y, yaw in sorted(poses):
        h.add(t, Pose2D(x, y, yaw))
    p = h.at(stamp_s)
    if not poses:
        assert p is None
        return
    assert all(math.isfinite(v) for v in p) and -math.pi <= p.yaw <= math.pi
    xs = [x for _, x, _, _ in poses]
    assert min(xs) - 1e-9 <= p.x <= max(xs) + 1e-9


def test_history_never_changes_a_list_a_reader_holds():
    # add() runs on the odometry callback's thread, at() on the scan callback's
    h = PoseHistory(keep_s=0.1)
    for i in range(5):
        h.add(0.05 * i, Pose2D(0.01 * i, 0.0, 0.0))
    held = h.poses
    before = list(held)
    h.add(10.0, Pose2D(1.0, 0.0, 0.0))                # trims everything older
    h.add(5.0, Pose2D(0.0, 0.0, 0.0))                 # time went backwards
    assert held == before
