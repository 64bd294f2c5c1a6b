"""OdomContinuity: spikes dropped, resets absorbed, ordinary motion passed through."""
import math

from hypothesis import given, strategies as st

from warmup_project.geometry import Pose2D
from warmup_project.perception.odometry import OdomContinuity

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
