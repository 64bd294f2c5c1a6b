"""The square sequencer against an ideal unicycle, and on the real drive-square recording."""
import math
import os

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control import square
from warmup_project.control.square import (SquareConfig, SquareSequencer, approach_speed,
                                           plan_polygon)
from warmup_project.geometry import wrap_angle
from warmup_project.score import Scorer, ScoreConfig

CONTROL_DT_S = 0.1          # the controller's default 10 Hz
SUBSTEPS = 10               # the unicycle integrates finer than the control rate
MAX_STEPS = 2000
BASE_MAX_ANGULAR_RADPS = 2.0   # the Controller base's default turn-rate cap
# The acceptance's time budget: 4 sides at full speed plus 4 quarter turns at the robot's limit
IDEAL_S = 4 * 1.0 / neato.MAX_LINEAR_MPS + 4 * (0.5 * math.pi) / neato.MAX_ANGULAR_RADPS
BAG = 'drive_square_2017.bag'


def drive(seq, start, delay_steps=0, odom_noise=None, rng=None):
    """Run the sequencer on a unicycle until STOP; returns (samples, states, commands).

    samples: (t, x, y, yaw, v, w) of the true robot, for the scorer. delay_steps: commands
    take effect this many control steps late. odom_noise: std of (x, y, yaw) noise on the
    pose given to the sequencer.
    """
    x, y, yaw = start
    t = 0.0
    pending = [(0.0, 0.0)] * delay_steps
    samples, states, commands = [(t, x, y, yaw, 0.0, 0.0)], [], []
    for _ in range(MAX_STEPS):
        pose = (x, y, yaw)
        if odom_noise is not None:
            pose = tuple(np.add(pose, rng.normal(0.0, odom_noise)))
        state, v, w = seq.step(pose)
        states.append(state)
        commands.append((v, w))
        if state == square.STOP:
            break
        pending.append(neato.clamp_twist(v, w, neato.MAX_LINEAR_MPS, BASE_MAX_ANGULAR_RADPS))
        v_do, w_do = pending.pop(0)
        h = CONTROL_DT_S / SUBSTEPS
        for _ in range(SUBSTEPS):
            x += v_do * math.cos(yaw) * h
            y += v_do * math.sin(yaw) * h
            yaw = wrap_angle(yaw + w_do * h)
            t += h
            samples.append((t, x, y, yaw, v_do, w_do))
    # a second of standing still at the end, as the real run has
    for _ in range(SUBSTEPS):
        t += CONTROL_DT_S
        samples.append((t, x, y, yaw, 0.0, 0.0))
    return samples, states, commands


def figures_of(samples):
    s = Scorer(ScoreConfig(task='square'))
    for row in samples:
        s.add_pose(*row)
    return s.figures()


def assert_square(fig, side_m=1.0, sides=4, closure_m=0.02, corner_deg=1.5, side_tol_m=0.02):
    assert fig['closure_error_m'] <= closure_m, fig
    assert len(fig['corners_deg']) == sides, fig
    for c in fig['corners_deg']:
        assert abs(c - 90.0) <= corner_deg, fig
    assert len(fig['sides_m']) == sides, fig
    for s in fig['sides_m']:
        assert abs(s - side_m) <= side_tol_m, fig


@pytest.mark.parametrize('start', [(0.0, 0.0, 0.0), (3.2, -1.7, 1.0), (-2.0, 5.0, math.pi - 0.01),
                                   (1.0, 1.0, -math.pi + 0.005), (0.4, -0.3, -math.pi)])
@pytest.mark.parametrize('turn', ['left', 'right'])
def test_square_closes_from_any_start(start, turn):
    seq = SquareSequencer(SquareConfig(turn=turn))
    samples, states, _ = drive(seq, start)
    assert states[-1] == square.STOP
    fig = figures_of(samples)
    assert_square(fig)
    sign = 1.0 if turn == 'left' else -1.0
    for c in fig['corners_signed_deg']:
        assert c * sign > 0.0
    # ends at its start heading, within the angle tolerance
    final_yaw = samples[-1][3]
    assert abs(wrap_angle(final_yaw - start[2])) <= 2 * seq.config.angle_tolerance_rad
    assert fig['square_time_s'] <= 1.5 * IDEAL_S, (fig['square_time_s'], IDEAL_S)


def test_square_with_latency_and_odometry_noise():
    rng = np.random.default_rng(7)
    seq = SquareSequencer()
    samples, states, _ = drive(seq, (0.5, 0.5, 2.0), delay_steps=1, odom_noise=(0.002, 0.002, 0.003),
                               rng=rng)
    assert states[-1] == square.STOP
    fig = figures_of(samples)
    assert_square(fig, closure_m=0.03, corner_deg=2.0, side_tol_m=0.03)
    assert fig['square_time_s'] <= 1.5 * IDEAL_S


def test_five_states_in_order():
    seq = SquareSequencer(SquareConfig(sides=2, side_m=0.5))
    _, states, _ = drive(seq, (0.0, 0.0, 0.0))
    compact = [s for k, s in enumerate(states) if k == 0 or s != states[k - 1]]
    assert compact == [square.MOVE_FORWARD, square.MOVE_TURN, square.MOVE_FORWARD,
                       square.MOVE_TURN, square.STOP]


def test_targets_are_wrapped_and_planned_once():
    seq = SquareSequencer()
    start = (2.0, -1.0, math.pi - 0.001)
    yaws, targets = [], []
    x, y, yaw = start
    for _ in range(MAX_STEPS):
        state, v, w = seq.step((x, y, yaw))
        if state == square.STOP:
            break
        targets.append(seq.target)
        x += v * math.cos(yaw) * CONTROL_DT_S
        y += v * math.sin(yaw) * CONTROL_DT_S
        yaw = wrap_angle(yaw + w * CONTROL_DT_S)
        yaws.append(seq.target.yaw)
    assert all(-math.pi <= a < math.pi for a in yaws)
    corners, headings = plan_polygon(start, 1.0, 4, 1.0)
    assert seq.corners == corners
    assert {round(t.x, 9) for t in targets if t.kind == 'point'} == \
        {round(c[0], 9) for c in corners[1:]}


def test_overshoot_ends_the_side():
    seq = SquareSequencer()
    seq.step((0.0, 0.0, 0.0))
    state, v, w = seq.step((1.2, 0.0, 0.0))     # already past the corner
    assert state == square.MOVE_TURN and v == 0.0 and w > 0.0


def test_heading_hold_steers_back_to_the_line():
    seq = SquareSequencer()
    seq.step((0.0, 0.0, 0.0))
    _, _, w_left_of_line = seq.step((0.3, 0.05, 0.0))
    _, _, w_right_of_line = seq.step((0.3, -0.05, 0.0))
    assert w_left_of_line < 0.0 < w_right_of_line
    _, v_away, _ = seq.step((0.3, 0.0, 2.0))    # facing well away from the side: no driving on
    assert v_away == 0.0


def test_reset_replans_from_the_current_pose():
    seq = SquareSequencer()
    for _ in range(30):
        seq.step((0.0, 0.0, 0.0))
    seq.reset()
    assert seq.corners is None and seq.state == square.CALC_FORWARD
    seq.step((5.0, 5.0, -0.5 * math.pi))
    assert seq.corners[0] == (5.0, 5.0)
    assert seq.corners[1][1] == pytest.approx(4.0)


def test_approach_speed():
    top, floor, gain, decel = 0.3, 0.03, 3.0, 0.5
    assert approach_speed(2.0, top, floor, gain, decel) == top
    assert approach_speed(0.0, top, floor, gain, decel) == floor
    assert approach_speed(-1.0, top, floor, gain, decel) == floor
    speeds = [approach_speed(d, top, floor, gain, decel) for d in np.linspace(0, 1, 50)]
    assert all(b >= a for a, b in zip(speeds, speeds[1:]))


def test_bad_config_refused():
    with pytest.raises(ValueError):
        SquareSequencer(SquareConfig(turn='up'))
    with pytest.raises(ValueError):
        SquareSequencer(SquareConfig(sides=0))


def test_driver_params_match_the_sequencer_config():
    """DriveSquare's Param table carries every field of SquareConfig, with the same defaults."""
    pytest.importorskip('rospy')
    from warmup_project.controllers.drive_square import DriveSquare
    table = {p.name: p.default for p in DriveSquare.PARAMS}
    for name in SquareConfig._fields:
        assert table[name] == getattr(SquareConfig(), name)


# --- real data -------------------------------------------------------------------------

def bags_dir():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.environ.get('WARMUP_BAGS', os.path.join(root, '..', 'shared', 'bags'))


def bag_odometry(name):
    """(t, x, y, yaw) of the robot's own /odom in a recording; skips when it is absent."""
    path = os.path.join(bags_dir(), name)
    if not os.path.exists(path):
        pytest.skip('recording %s not found (set WARMUP_BAGS to the bags folder)' % path)
    rosbag = pytest.importorskip('rosbag')
    from warmup_project.geometry import yaw_from_quaternion
    rows = []
    with rosbag.Bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=['/odom']):
            p, q = msg.pose.pose.position, msg.pose.pose.orientation
            rows.append((msg.header.stamp.to_sec(), p.x, p.y,
                         yaw_from_quaternion(q.x, q.y, q.z, q.w)))
    return rows


def test_sequencer_reads_the_recorded_odometry():
    rows = bag_odometry(BAG)
    assert len(rows) > 100
    first = rows[0]
    assert math.hypot(first[1], first[2]) > 0.05      # the recording does not start at (0, 0)
    seq = SquareSequencer()
    kinds = set()
    for _, x, y, yaw in rows:
        state, v, w = seq.step((x, y, yaw))
        assert state in square.STATES
        assert math.isfinite(v) and math.isfinite(w)
        assert 0.0 <= v <= seq.config.linear_mps + 1e-9
        assert abs(w) <= seq.config.angular_radps + 1e-9
        if seq.target is not None:
            t = seq.target
            kinds.add(t.kind)
            assert all(math.isfinite(a) for a in (t.x, t.y, t.yaw))
            assert -math.pi <= t.yaw < math.pi
    # the plan starts where the recording starts
    assert seq.corners[0] == pytest.approx((first[1], first[2]))
    assert all(-math.pi <= h < math.pi for h in seq.headings)
    assert kinds    # it computed targets


def test_a_wall_beside_the_first_side_does_not_make_the_square_crawl():
    """Furniture or a wall 8 cm beside the way is background after a second: the square drives
    past at SETTLED_BESIDE_MPS, not at a crawl (38 s: squares among furniture timed out)."""
    from warmup_project.evaluate.episode import run_scene
    from warmup_project.evaluate.scene import Scene
    world = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
             'walls': [[[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]],
                       [[-0.5, -0.25], [1.5, -0.25]]]}
    scene = Scene('wall_beside', 'square', 'test', world, 45.0, {'side_m': 1.0},
                  {'task': 'square', 'side_m': 1.0})
    result = run_scene(scene, seed=1)
    assert result['success'], result['why']
    assert result['figures']['touches'] == 0
    assert result['figures']['square_time_s'] < 30.0     # 26 s; an open room's: 21 s


@pytest.mark.parametrize('offset', [0.5 * math.pi, -0.5 * math.pi, math.pi])
@pytest.mark.parametrize('turn', ['left', 'right'])
def test_a_square_planned_turned_turns_first_and_ends_at_the_start_heading(offset, turn):
    start = (0.4, -0.3, 0.7)
    seq = SquareSequencer(SquareConfig(turn=turn))
    seq.plan(start, offset)
    samples, states, _ = drive(seq, start)
    assert states[0] == square.MOVE_TURN and states[-1] == square.STOP
    # after the first turn: four sides of the square, closed
    turned = next(i for i, row in enumerate(samples) if i and row[4] > 0.0) - 1
    fig = figures_of(samples[turned:])
    assert fig['closure_error_m'] <= 0.02, fig
    assert len(fig['sides_m']) == 4 and all(abs(s - 1.0) <= 0.02 for s in fig['sides_m']), fig
    first_corner = seq.corners[1]
    assert math.atan2(first_corner[1] - start[1], first_corner[0] - start[0]) == \
        pytest.approx(wrap_angle(start[2] + offset), abs=1e-9)
    assert abs(wrap_angle(samples[-1][3] - start[2])) <= 2 * seq.config.angle_tolerance_rad


def test_a_plan_that_is_no_plan_changes_nothing():
    seq = SquareSequencer()
    seq.plan((float('nan'), 0.0, 0.0), 0.5)
    seq.plan((0.0, 0.0, 0.0), float('nan'))
    assert seq.corners is None
    seq.plan((0.0, 0.0, 0.0), 0.5 * math.pi)
    seq.plan((0.0, 0.0, 0.0), 0.0)           # planned again, straight on: no turn first
    assert seq.side == 0 and seq.state == square.CALC_FORWARD
    assert seq.step((0.0, 0.0, 0.0))[0] == square.MOVE_FORWARD
