"""The scorer's figures on synthetic trajectories whose answers are known."""
import json
import math
import os

import numpy as np
import pytest

from warmup_project import score
from warmup_project.score import Scorer, ScoreConfig
from warmup_project.score_path import nearest_surface, rates_from_poses

DT_S = 0.02      # ground truth at 50 Hz
SQUARE_SPEED_MPS = 0.3
TURN_RADPS = 1.0
PAUSE_S = 0.5


def unicycle(commands, start=(0.0, 0.0, 0.0), dt=DT_S):
    """Samples (t, x, y, yaw, v, w) of an ideal unicycle doing (duration_s, v, w) commands."""
    x, y, yaw = start
    t = 0.0
    out = [(t, x, y, yaw, 0.0, 0.0)]
    for duration, v, w in commands:
        n = max(1, int(math.ceil(duration / dt)))
        h = duration / n
        for _ in range(n):
            x += v * math.cos(yaw) * h
            y += v * math.sin(yaw) * h
            yaw = score_wrap(yaw + w * h)
            t += h
            out.append((t, x, y, yaw, v, w))
    return out


def score_wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def square_commands(sides=(1.0, 1.0, 1.0, 1.0), turn_rad=0.5 * math.pi, final_turn=True):
    cmds = [(1.0, 0.0, 0.0)]
    for k, side in enumerate(sides):
        cmds += [(side / SQUARE_SPEED_MPS, SQUARE_SPEED_MPS, 0.0), (PAUSE_S, 0.0, 0.0)]
        if final_turn or k + 1 < len(sides):
            cmds += [(abs(turn_rad) / TURN_RADPS, 0.0, math.copysign(TURN_RADPS, turn_rad)),
                     (PAUSE_S, 0.0, 0.0)]
    return cmds + [(1.0, 0.0, 0.0)]


def scored(samples, with_twist=True, **config):
    s = Scorer(ScoreConfig(**config))
    for t, x, y, yaw, v, w in samples:
        if with_twist:
            s.add_pose(t, x, y, yaw, v, w)
        else:
            s.add_pose(t, x, y, yaw)
    return s


# --- square -------------------------------------------------------------------------------

@pytest.mark.parametrize('with_twist', [True, False])
@pytest.mark.parametrize('start', [(0.0, 0.0, 0.0), (2.0, -3.0, math.pi - 0.01), (-1.0, 1.0, -3.1)])
def test_exact_square(with_twist, start):
    fig = scored(unicycle(square_commands(), start), with_twist, task='square').figures()
    assert fig['closure_error_m'] == pytest.approx(0.0, abs=1e-6)
    assert fig['closure_heading_deg'] == pytest.approx(0.0, abs=1e-3)
    assert fig['corners_deg'] == pytest.approx([90.0] * 4, abs=0.01)
    assert fig['corners_signed_deg'] == pytest.approx([90.0] * 4, abs=0.01)
    assert fig['sides_m'] == pytest.approx([1.0] * 4, abs=0.002)
    moving_s = 4 * (1.0 / SQUARE_SPEED_MPS + 0.5 * math.pi / TURN_RADPS) + 7 * PAUSE_S
    assert fig['square_time_s'] == pytest.approx(moving_s, abs=0.5)
    json.dumps(fig)


def test_right_turns_are_negative_when_signed():
    fig = scored(unicycle(square_commands(turn_rad=-0.5 * math.pi)), task='square').figures()
    assert fig['corners_deg'] == pytest.approx([90.0] * 4, abs=0.01)
    assert fig['corners_signed_deg'] == pytest.approx([-90.0] * 4, abs=0.01)


def test_square_with_a_short_side():
    fig = scored(unicycle(square_commands(sides=(1.0, 0.8, 1.0, 1.0))), task='square').figures()
    assert fig['sides_m'] == pytest.approx([1.0, 0.8, 1.0, 1.0], abs=0.002)
    assert fig['closure_error_m'] == pytest.approx(0.2, abs=0.002)


def test_square_without_the_final_turn_has_three_corners():
    fig = scored(unicycle(square_commands(final_turn=False)), task='square').figures()
    assert len(fig['corners_deg']) == 3
    assert len(fig['sides_m']) == 4


def test_short_turns_measured():
    """Corners of 85 degrees (the original's undershoot) are reported as 85."""
    fig = scored(unicycle(square_commands(turn_rad=math.radians(85.0))), task='square').figures()
    assert fig['corners_deg'] == pytest.approx([85.0] * 4, abs=0.05)


def test_a_turn_the_long_way_round_is_not_called_a_right_angle():
    cmds = [(1.0 / SQUARE_SPEED_MPS, SQUARE_SPEED_MPS, 0.0),
            (1.5 * math.pi / TURN_RADPS, 0.0, -TURN_RADPS),      # 270 to the right
            (1.0 / SQUARE_SPEED_MPS, SQUARE_SPEED_MPS, 0.0)]
    fig = scored(unicycle(cmds), task='square').figures()
    assert fig['corners_signed_deg'] == pytest.approx([-270.0], abs=0.05)
    assert fig['corners_deg'] == pytest.approx([270.0], abs=0.05)


def test_noisy_square_with_wobble_and_a_pause_mid_side():
    rng = np.random.default_rng(3)
    cmds = [(1.0, 0.0, 0.0)]
    for _ in range(4):
        # a side in two halves with a stop between, and a heading hold that wobbles
        for _ in range(2):
            for k in range(10):
                cmds.append((0.5 / SQUARE_SPEED_MPS / 10, SQUARE_SPEED_MPS,
                             0.15 * (1 if k % 2 else -1)))
            cmds.append((0.4, 0.0, 0.0))
        cmds += [(0.5 * math.pi / TURN_RADPS, 0.0, TURN_RADPS), (PAUSE_S, 0.0, 0.0)]
    samples = unicycle(cmds + [(1.0, 0.0, 0.0)])
    noisy = [(t, x + rng.normal(0, 0.002), y + rng.normal(0, 0.002), yaw + rng.normal(0, 0.005),
              v + rng.normal(0, 0.01), w + rng.normal(0, 0.05)) for t, x, y, yaw, v, w in samples]
    for with_twist in (True, False):
        fig = scored(noisy, with_twist, task='square').figures()
        assert len(fig['corners_deg']) == 4, fig
        assert fig['corners_deg'] == pytest.approx([90.0] * 4, abs=1.5)
        assert fig['sides_m'] == pytest.approx([1.0] * 4, abs=0.02)
        assert fig['closure_error_m'] < 0.03


def test_a_side_that_stops_short_and_creeps_on_is_one_side():
    # the last side slowed by something near it: it stops 0.14 m short of the end, then
    # creeps on (too short a run to be a side of its own); it is 1 m, not 0.86 (square_clutter_158,
    # seed 113)
    creep_mps = 0.1
    cmds = square_commands(sides=(1.0, 1.0, 1.0), final_turn=True)[:-1]
    cmds += [(0.86 / SQUARE_SPEED_MPS, SQUARE_SPEED_MPS, 0.0), (PAUSE_S, 0.0, 0.0),
             (0.14 / creep_mps, creep_mps, 0.0), (1.0, 0.0, 0.0)]
    fig = scored(unicycle(cmds), task='square').figures()
    assert fig['sides_m'] == pytest.approx([1.0] * 4, abs=0.002)
    assert fig['corners_deg'] == pytest.approx([90.0] * 3, abs=0.01)
    assert fig['closure_error_m'] == pytest.approx(0.0, abs=1e-6)
    # a short run after a turn of 45 degrees is part of the corner, not of the side before
    # it (though it moves on that side's way), and so is one backing up
    for turn, creep in ((math.radians(45.0), creep_mps), (0.0, -creep_mps)):
        cmds = square_commands(sides=(1.0,), final_turn=False)[:-1]
        cmds += [(turn / TURN_RADPS, 0.0, TURN_RADPS), (0.1 / creep_mps, creep, 0.0),
                 (1.0, 0.0, 0.0)]
        fig = scored(unicycle(cmds), task='square').figures()
        assert fig['sides_m'] == pytest.approx([1.0], abs=0.002), (turn, creep)
    # nor do short runs after small turns add up to a side that turned a corner
    cmds = square_commands(sides=(1.0,), final_turn=False)[:-1]
    for _ in range(4):
        cmds += [(math.radians(20.0) / TURN_RADPS, 0.0, TURN_RADPS),
                 (0.05 / creep_mps, creep_mps, 0.0), (PAUSE_S, 0.0, 0.0)]
    fig = scored(unicycle(cmds + [(1.0, 0.0, 0.0)]), task='square').figures()
    assert fig['sides_m'] == pytest.approx([1.0 + 0.05 * math.cos(math.radians(20.0))],
                                           abs=0.002)


def test_a_side_that_sets_off_stops_and_goes_on_is_one_side():
    # the first side: 0.12 m, a stop, then the rest (square_clutter_017, seed 3: 0.88 m)
    creep_mps = 0.1
    cmds = [(1.0, 0.0, 0.0), (0.12 / creep_mps, creep_mps, 0.0), (PAUSE_S, 0.0, 0.0)]
    cmds += square_commands()[1:]
    cmds[3] = (0.88 / SQUARE_SPEED_MPS, SQUARE_SPEED_MPS, 0.0)
    fig = scored(unicycle(cmds), task='square').figures()
    assert fig['sides_m'] == pytest.approx([1.0] * 4, abs=0.002)
    assert fig['corners_deg'] == pytest.approx([90.0] * 4, abs=0.01)
    # a short run that backs up, or that comes before a turn, does not begin the side
    for lead in ([(0.1 / creep_mps, -creep_mps, 0.0), (PAUSE_S, 0.0, 0.0)],
                 [(0.1 / creep_mps, creep_mps, 0.0),
                  (math.radians(45.0) / TURN_RADPS, 0.0, -TURN_RADPS)]):
        cmds = [(1.0, 0.0, 0.0)] + lead + square_commands()[1:]
        fig = scored(unicycle(cmds), task='square').figures()
        assert fig['sides_m'][0] == pytest.approx(1.0, abs=0.002), lead


def test_recorded_square_reads_like_the_recording():
    """The 2017 drive-square bag: three corners short of 90 and sides short of 1 m."""
    pytest.importorskip('rosbag')
    from test_square import bag_odometry
    rows = bag_odometry('drive_square_2017.bag')
    s = Scorer(ScoreConfig(task='square'))
    for t, x, y, yaw in rows:
        s.add_pose(t, x, y, yaw)
    fig = s.figures()
    assert fig['closure_error_m'] == pytest.approx(0.24, abs=0.03)    # "0.2 m from its start"
    assert 3 <= len(fig['corners_deg']) <= 4
    assert all(75.0 < c < 95.0 for c in fig['corners_deg'])
    assert all(0.7 < side < 1.05 for side in fig['sides_m'])


# --- rates ------------------------------------------------------------------------------------

def test_rates_from_repeated_poses_do_not_spike():
    """Odometry repeating each pose three times (as the Neato's does) still gives steady rates."""
    t = np.arange(0.0, 5.0, 0.05)
    x_true = 0.2 * t
    x = x_true[(np.arange(len(t)) // 3) * 3]      # each pose held for 3 messages
    v, w = rates_from_poses(t, x, np.zeros_like(t), np.zeros_like(t))
    middle = slice(10, -10)
    assert np.all(np.abs(v[middle] - 0.2) < 0.06)
    assert np.all(w == 0.0)


# --- common: bumps and path ------------------------------------------------------------------

def test_bumps_contact_and_impact_speed():
    samples = unicycle([(2.0, 0.25, 0.0), (1.0, 0.0, 0.0), (2.0, 0.1, 0.0), (1.0, 0.0, 0.0)])
    s = scored(samples, task='any')
    for t in np.arange(0.0, 6.0, 0.1):
        pressed = (2.0 <= t < 2.5) or (5.0 <= t < 5.3)
        s.add_bump(t, pressed)
    fig = s.figures()
    assert fig['bumps'] == 2
    assert fig['contact_s'] == pytest.approx(0.8, abs=0.11)
    assert fig['max_speed_at_bump_mps'] == pytest.approx(0.25)
    assert fig['path_length_m'] == pytest.approx(0.7, abs=1e-6)
    assert fig['duration_s'] == pytest.approx(6.0)


def test_empty_scorer_gives_nulls_not_errors():
    fig = Scorer().figures()
    assert fig['duration_s'] == 0.0 and fig['bumps'] == 0
    assert fig['closure_error_m'] is None and fig['wall_distance_m'] is None
    assert fig['person_distance_m'] is None and fig['goal_reached'] is None
    json.dumps(fig)


def test_task_selects_figures():
    fig = scored(unicycle([(1.0, 0.2, 0.0)]), task='goal', goal_x=1.0, goal_y=0.0).figures()
    assert 'goal_reached' in fig and 'closure_error_m' not in fig and 'wall_distance_m' not in fig
    with pytest.raises(ValueError):
        Scorer(ScoreConfig(task='dance'))


def test_non_finite_poses_are_ignored():
    s = Scorer()
    assert not s.add_pose(0.0, float('nan'), 0.0, 0.0)
    assert s.add_pose(0.0, 0.0, 0.0, 0.0)
    assert s.pose_count == 1


def test_samples_of_one_time_keep_their_order():
    """score_node stamps bumps on arrival: a burst of queued messages shares one time. A
    release queued after a press at that time is a release, not a second press."""
    s = Scorer()
    for t, pressed in ((1.0, True), (1.05, True), (1.05, False), (1.5, False)):
        s.add_bump(t, pressed)
        s.add_contact(t, pressed)
    fig = s.figures()
    assert (fig['bumps'], fig['touches']) == (1, 1)
    assert fig['contact_s'] == pytest.approx(0.05)


def test_samples_at_no_time_and_an_infinite_twist_are_left_out():
    s = Scorer()
    assert not s.add_bump(float('nan'), True) and not s.add_contact(float('inf'), True)
    assert not s.add_cmd(float('nan'), 0.1, 0.0)
    for i in range(11):                 # 1 m at 1 m/s, the twist given as infinite
        assert s.add_pose(0.1 * i, 0.1 * i, 0.0, 0.0, float('inf'), 0.0)
    s.add_bump(1.0, True)
    fig = s.figures()
    assert fig['bumps'] == 1 and fig['cmd_count'] == 0 and math.isfinite(fig['contact_s'])
    assert fig['max_speed_at_bump_mps'] == pytest.approx(1.0)    # from the poses
    json.loads(s.to_json())             # valid JSON: no Infinity, no NaN


def test_a_jump_further_than_the_robot_drives_is_a_reset():
    s = Scorer()
    assert not s.jumped(0.0, 5.0, 5.0)          # no sample yet
    s.add_pose(0.0, 0.0, 0.0, 0.0)
    assert not s.jumped(0.05, 0.02, 0.0)        # a drive
    assert not s.jumped(10.0, 3.0, 0.0)         # 3 m in 10 s: a drive
    assert s.jumped(0.05, 1.0, 0.0)             # 1 m in 50 ms: put back (sim/reset)


# --- wall --------------------------------------------------------------------------------------

CORRIDOR = np.array([[-1.0, 0.0, 4.0, 0.0],      # the wall on the right, along +x
                     [4.0, 0.0, 4.0, 5.0]])      # then along +y at x = 4


def wall_run(distance_m=0.5, wobble_m=0.02):
    """Drive along y = distance with a small lateral sine, turn left in place, then drive
    along x = 4 - distance: the wall on the right all the way."""
    samples, t = [], 0.0
    speed = 0.2
    x_turn = 4.0 - distance_m
    for x in np.arange(0.0, x_turn, speed * DT_S):
        y = distance_m + wobble_m * math.sin(2.0 * math.pi * t / 4.0)
        samples.append((t, x, y, 0.0, speed, 0.0))
        t += DT_S
    for a in np.arange(0.0, 0.5 * math.pi, TURN_RADPS * DT_S):
        samples.append((t, x_turn, distance_m, a, 0.0, TURN_RADPS))
        t += DT_S
    for y in np.arange(distance_m, 4.0, speed * DT_S):
        samples.append((t, x_turn, y, 0.5 * math.pi, speed, 0.0))
        t += DT_S
    return samples


def test_wall_figures():
    s = scored(wall_run(), task='wall', segments=CORRIDOR, distance_m=0.5, wall_band_m=0.05)
    fig = s.figures()
    assert fig['wall_distance_m'] == pytest.approx(0.5, abs=0.01)
    assert fig['wall_within_band_fraction'] == pytest.approx(1.0)
    assert fig['wall_distance_p05_m'] >= 0.47 and fig['wall_distance_p95_m'] <= 0.53
    assert fig['wall_heading_error_deg'] == pytest.approx(0.0, abs=0.01)
    assert fig['corners'] == 1
    assert fig['wall_samples'] > 100


def test_wall_band_fraction_and_heading_error():
    # 5 cm further out on the first leg only, 3 degrees off the wall everywhere
    samples = [(t, x, y + (0.05 if yaw < 0.1 else 0.0), yaw + math.radians(3.0), v, w)
               for t, x, y, yaw, v, w in wall_run(wobble_m=0.0)]
    fig = scored(samples, task='wall', segments=CORRIDOR, distance_m=0.5,
                 wall_band_m=0.04).figures()
    # both legs are 3.5 m long: about half of the judged time is out of the band
    assert 0.4 < fig['wall_within_band_fraction'] < 0.6
    assert fig['wall_distance_p95_m'] == pytest.approx(0.55, abs=0.005)
    assert fig['wall_heading_error_deg'] == pytest.approx(3.0, abs=0.01)


def test_wall_approach_is_not_judged():
    """Driving straight at the wall, then along it: only the part along it counts."""
    approach = unicycle([(1.5 / 0.2, 0.2, 0.0)], start=(2.0, -3.0, 0.5 * math.pi))
    t0 = approach[-1][0]
    along = [(t0 + t + DT_S, x, y, yaw, v, w)
             for t, x, y, yaw, v, w in unicycle([(PAUSE_S, 0.0, 0.0),
                                                 (0.5 * math.pi / TURN_RADPS, 0.0, -TURN_RADPS),
                                                 (10.0, 0.2, 0.0)], start=approach[-1][1:4])]
    walls = np.array([[-5.0, -1.0, 10.0, -1.0]])
    fig = scored(approach + along, task='wall', segments=walls, distance_m=0.5).figures()
    assert fig['wall_within_band_fraction'] == pytest.approx(1.0)
    assert fig['wall_distance_m'] == pytest.approx(0.5, abs=1e-6)


def test_wall_without_world_still_counts_corners():
    fig = scored(wall_run(), task='wall').figures()
    assert fig['wall_distance_m'] is None and fig['corners'] == 1


def test_nearest_surface_segments_and_obstacles():
    d, direction = nearest_surface([0.0, 2.0, 5.0], [1.0, 0.5, 5.0], segments=[[-1, 0, 1, 0]],
                                   obstacles=[[2.0, 1.0, 0.2]])
    assert d[0] == pytest.approx(1.0) and abs(math.sin(direction[0])) < 1e-9
    assert d[1] == pytest.approx(0.3)                                  # the obstacle is nearer
    # the nearest obstacle point is straight below (2.0, 0.5): its tangent runs along x
    assert abs(math.cos(direction[1])) == pytest.approx(1.0)
    d_none, _ = nearest_surface([0.0], [0.0])
    assert d_none[0] == math.inf


# --- person ------------------------------------------------------------------------------------

def person_run(gap_m=0.8, lost_from_s=None, lost_for_s=0.0, lost_gap_m=1.5, duration_s=30.0):
    """A person walking +x at 0.25 m/s; the robot gap_m behind (lost_gap_m during a loss)."""
    robot, person = [], []
    for t in np.arange(0.0, duration_s, 0.1):
        px = 1.0 + 0.25 * t
        gap = gap_m
        if lost_from_s is not None and lost_from_s <= t < lost_from_s + lost_for_s:
            gap = lost_gap_m
        if t < 2.0:
            gap = 2.0          # the start: far away, not yet locked
        robot.append((t, px - gap, 0.0, 0.0, 0.25, 0.0))
        person.append((t, px, 0.0))
    return robot, person


def score_person(robot, person, **config):
    s = scored(robot, task='person', **config)
    for t, x, y in person:
        s.add_person(t, x, y)
    return s.figures()


def test_person_steady_follow():
    fig = score_person(*person_run())
    assert fig['person_distance_m'] == pytest.approx(0.8, abs=1e-6)
    assert fig['person_within_band_fraction'] == pytest.approx(1.0)
    assert fig['person_losses'] == 0
    assert fig['min_person_distance_m'] == pytest.approx(0.8, abs=1e-6)


def test_person_loss_counted_and_band_fraction():
    fig = score_person(*person_run(lost_from_s=10.0, lost_for_s=3.0))
    assert fig['person_losses'] == 1
    assert fig['person_within_band_fraction'] == pytest.approx(1.0 - 3.0 / 28.0, abs=0.01)
    short = score_person(*person_run(lost_from_s=10.0, lost_for_s=1.0))
    assert short['person_losses'] == 0


def test_a_follower_that_reaches_the_band_only_at_the_end_is_not_excused():
    # in band for the last 6 s of 60 only: the share counts from PERSON_FIND_S at the latest
    from warmup_project.score import PERSON_FIND_S
    robot, person = [], []
    for k in range(601):
        t = 0.1 * k
        gap = 1.6 if t < 54.0 else 0.8
        robot.append((t, 0.0, 0.0, 0.0, 0.0, 0.0))
        person.append((t, gap, 0.0))
    fig = score_person(robot, person)
    assert fig['person_within_band_fraction'] == pytest.approx(
        6.0 / (60.0 - PERSON_FIND_S), abs=0.01)
    # found within PERSON_FIND_S: counted from then, as before
    early = [(t, 1.6 if t < 5.0 else 0.8, y) for t, _, y in person]
    assert score_person(robot, early)['person_within_band_fraction'] == pytest.approx(1.0)


def test_person_never_in_band():
    fig = score_person(*person_run(gap_m=2.0))
    assert fig['person_within_band_fraction'] == 0.0
    assert fig['person_distance_m'] == pytest.approx(2.0)


def test_person_absent_gives_nulls():
    fig = scored(person_run()[0], task='person').figures()
    assert fig['person_distance_m'] is None


# --- goal ----------------------------------------------------------------------------------------

def test_goal_in_the_start_frame():
    start = (1.0, 2.0, 0.5 * math.pi)
    samples = unicycle([(1.0, 0.0, 0.0), (1.5 / 0.25, 0.25, 0.0), (1.0, 0.0, 0.0)], start)
    fig = scored(samples, task='goal', goal_x=1.5, goal_y=0.0, goal_tolerance_m=0.2).figures()
    assert fig['goal_x_m'] == pytest.approx(1.0) and fig['goal_y_m'] == pytest.approx(3.5)
    assert fig['goal_reached'] is True
    assert fig['time_to_goal_s'] == pytest.approx(1.3 / 0.25, abs=0.1)
    assert fig['final_goal_distance_m'] == pytest.approx(0.0, abs=1e-6)


def test_goal_not_reached():
    samples = unicycle([(2.0, 0.25, 0.0)])
    fig = scored(samples, task='goal', goal_x=2.0, goal_y=1.0).figures()
    assert fig['goal_reached'] is False and fig['time_to_goal_s'] is None
    assert fig['min_goal_distance_m'] == pytest.approx(math.hypot(1.5, 1.0), abs=1e-4)


def test_excursions():
    t = np.arange(0.0, 10.0, 0.1)
    outside = ((t > 2.0) & (t < 5.0)) | ((t > 6.0) & (t < 7.0))
    assert score.count_excursions(t, outside, 2.0) == 1


# --- the node's params (pure parts; no master) -------------------------------------------------

def node_config(**values):
    pytest.importorskip('rospy')
    from warmup_project import score_node
    from warmup_project.params import read_params
    params = read_params(score_node.PARAMS, lambda name, default: values.get(name[1:], default),
                         prefix='~')
    return score_node.config_from_params(params)


def test_node_params_defaults_and_goal():
    c = node_config()
    assert c.task == 'any' and c.side_m == 1.0 and c.follow_m == 0.8 and c.band_m == 0.2
    assert c.distance_m == 0.5 and c.wall_band_m == 0.05 and c.goal_tolerance_m == 0.2
    assert c.goal_x is None and c.goal_y is None and c.segments is None
    c = node_config(goal_x=2.5, goal_y='-1')
    assert (c.goal_x, c.goal_y) == (2.5, -1.0)


def test_node_params_refused():
    from warmup_project.params import ParamError
    with pytest.raises(ParamError):
        node_config(task='dance')
    with pytest.raises(ParamError):
        node_config(goal_x='north')
    with pytest.raises(ParamError):
        node_config(band_m=-0.1)


def test_node_loads_the_world_for_wall_distances():
    pytest.importorskip('yaml')
    c = node_config(world='room', task='wall')
    assert c.segments.shape[1] == 4 and len(c.segments) >= 4
    fig = scored([(t, x, 1.5, 0.0, 0.2, 0.0) for t, x in zip(np.arange(0, 10, 0.1),
                                                             np.arange(-1.0, 1.0, 0.02))],
                 **c._asdict()).figures()
    assert fig['wall_distance_m'] == pytest.approx(0.5, abs=1e-6)    # the room's y = 2 wall
