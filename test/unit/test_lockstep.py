"""The lockstep runner: the real controllers against the simulator's core, no master."""
import math

import pytest
from geometry_msgs.msg import Twist

from warmup_project import neato, score
from warmup_project.controllers.base import Controller, DONE
from warmup_project.controllers.drive_square import DriveSquare
from warmup_project.evaluate.episode import run_scene
from warmup_project.evaluate.families import generate
from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
from warmup_project.world import load_world, world_from_dict

quiet_ros_logging()

OPEN_ROOM = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
             'walls': [[[-3, -3], [3, -3], [3, 3], [-3, 3], [-3, -3]]]}


class Constant(Controller):
    """Drives a fixed command for a while, then says done."""
    NAME = 'constant'
    NEEDS = ('odom',)

    def __init__(self, command, until_s, **kwargs):
        super(Constant, self).__init__(**kwargs)
        self.command, self.until_s = command, until_s

    def step(self, now_s):
        return DONE if now_s >= self.until_s else self.command


def test_a_controller_drives_the_simulated_robot_by_ground_truth():
    runner = Lockstep(world_from_dict(OPEN_ROOM), {'noise': False}, duration_s=5.0)
    ctl = Constant((0.2, 0.0), until_s=2.0, io=runner.io)
    assert runner.run(ctl.run) == DONE
    runner.advance_to(3.0)
    x, y, _ = runner.core.robot.pose
    # 2 s at 0.2 m/s, less the wheels' ramp up and down
    assert x == pytest.approx(0.4, abs=0.03) and abs(y) < 1e-6
    assert runner.now_s() == pytest.approx(3.0)


def test_time_is_sim_time_and_the_loop_runs_at_its_rate():
    runner = Lockstep(world_from_dict(OPEN_ROOM), {'noise': False}, duration_s=2.0)
    stamps = []

    class Clocked(Constant):
        def step(self, now_s):
            stamps.append(now_s)
            return (0.0, 0.0)

    ctl = Clocked((0.0, 0.0), until_s=99.0, io=runner.io, overrides={'rate_hz': 10.0})
    runner.run(ctl.run)
    gaps = [b - a for a, b in zip(stamps[:-1], stamps[1:])]
    assert gaps and all(g == pytest.approx(0.1, abs=1e-6) for g in gaps)
    assert stamps[-1] <= 2.0


def test_commands_go_through_the_guard():
    """A controller that falls silent is stopped by cmd_guard's timeout, as in ROS."""
    runner = Lockstep(world_from_dict(OPEN_ROOM), {'noise': False}, duration_s=4.0)
    pub = runner.io.publisher('cmd_vel', Twist)
    msg = Twist()
    msg.linear.x = 0.2
    runner.advance_to(0.5)
    pub.publish(msg)                # one command, then nothing
    runner.advance_to(1.0)
    assert runner.core.robot.twist_mps_radps[0] == pytest.approx(0.2)
    runner.advance_to(2.0)          # past the guard's 0.5 s timeout
    assert runner.core.robot.twist_mps_radps[0] == pytest.approx(0.0)
    msg.linear.x = math.nan
    pub.publish(msg)
    runner.advance_to(2.5)
    assert runner.core.robot.twist_mps_radps[0] == 0.0


def test_the_scorer_sees_the_ground_truth():
    runner = Lockstep(world_from_dict(OPEN_ROOM), {'noise': False}, duration_s=3.0,
                      score_config=score.ScoreConfig(task='any', segments=[], obstacles=[]))
    ctl = Constant((0.2, 0.0), until_s=2.0, io=runner.io)
    runner.run(ctl.run)
    runner.run_out()
    f = runner.scorer.figures()
    assert f['path_length_m'] == pytest.approx(runner.core.robot.pose.x, abs=1e-3)
    assert f['touches'] == 0 and f['bumps'] == 0


def test_a_scene_and_a_seed_give_the_same_figures_every_time():
    scene = generate('square', 'clutter', 3, 1)[0]
    a, b = run_scene(scene, seed=4), run_scene(scene, seed=4)
    assert a['figures'] == b['figures'] and a['path'] == b['path']
    c = run_scene(scene, seed=5)
    assert c['figures'] != a['figures']       # the seed draws the noise


def test_the_square_in_lockstep_is_the_square_of_the_rostest():
    """drive_square.test's figures, in lockstep: the same controller, the same world."""
    runner = Lockstep(load_world('empty'), {'seed': 1}, duration_s=40.0,
                      score_config=score.ScoreConfig(task='square', side_m=1.0))
    assert runner.run(DriveSquare(io=runner.io).run) == DONE
    runner.advance_to(runner.now_s() + 1.0)
    f = runner.scorer.figures()
    assert f['closure_error_m'] < 0.05
    assert all(abs(c - 90.0) < 3.0 for c in f['corners_deg'])
    assert all(abs(s - 1.0) < 0.05 for s in f['sides_m'])


def test_a_blind_laser_stops_a_controller_in_lockstep_too():
    """Faults act in lockstep as in ROS: a laser that goes blind stops the wall follower."""
    from warmup_project.controllers.wall_follow import WallFollow
    from warmup_project.sim import faults
    world = load_world('corridor')
    runner = Lockstep(world, {'seed': 1, 'faults': [faults.make_fault('laser_blind', 3.0, 3.0)]},
                      duration_s=6.0)
    speeds = []
    runner.probes.append(lambda r: speeds.append((r.core.now_s, r.core.robot.twist_mps_radps[0])))
    runner.run(WallFollow(io=runner.io).run)
    # stale_s (1 s) after the last scan plus the wheels' ramp: at rest
    late = [abs(v) for t, v in speeds if 4.6 <= t <= 6.0]
    assert late and max(late) < 1e-6
    assert any(abs(v) > 0.05 for t, v in speeds if t < 3.0)
    assert neato.LASER_FRAME          # the static transform the lockstep io answers


def test_a_stuck_side_switch_does_not_back_the_wall_follower_off_for_good():
    """A real Neato's switch once read pressed for 10 s. Each bump message restarted the wall
    follower's back-off, so it reversed for as long as the switch stuck; now the switch is
    taken as stuck after BUMP_STUCK_S and the robot follows its wall again."""
    from warmup_project.control.bump_reaction import BUMP_STUCK_S
    from warmup_project.controllers.wall_follow import WallFollow
    from warmup_project.sim import faults
    stuck_at, stuck_for = 4.0, 20.0
    runner = Lockstep(load_world('room'), {'seed': 1, 'faults': [
        faults.make_fault('bump_stuck', stuck_at, stuck_for, 3)]}, duration_s=stuck_at + 12.0)
    speeds = []
    runner.probes.append(lambda r: speeds.append((r.core.now_s, r.core.robot.twist_mps_radps[0])))
    runner.run(WallFollow(io=runner.io).run)
    later = [v for t, v in speeds if t >= stuck_at + BUMP_STUCK_S + 2.0]
    assert later and max(later) > 0.1, 'never drove on: %.3f m/s at most' % max(later)
    assert sum(1 for v in later if v < -0.01) == 0      # no more backing off


@pytest.mark.parametrize('fault', ['laser_frozen', 'laser_frame', 'laser_blind'])
def test_a_laser_that_stops_pauses_the_square_which_then_closes(fault):
    """The square runs on odometry, but its laser keeps it off things: a laser that worked
    and then stops (frozen: no scan; no transform for its frame; blind: one empty scan, then
    none, as the Neato's driver sends it, right after returns within 4 m: no open space)
    pauses it, and it goes on once the laser is back, closing as it would have."""
    from warmup_project.sim import faults
    at_s, for_s = 4.0, 3.0          # shorter than blocked_timeout_s (4 s)
    runner = Lockstep(load_world('room'), {'seed': 1, 'faults': [
        faults.make_fault(fault, at_s, for_s)]}, duration_s=60.0,
        score_config=score.ScoreConfig(task='square', side_m=1.0))
    speeds = []
    runner.probes.append(lambda r: speeds.append((r.core.now_s, r.core.robot.twist_mps_radps)))
    square = DriveSquare(io=runner.io)
    assert runner.run(square.run) == DONE
    runner.advance_to(runner.now_s() + 1.0)
    # frozen: noticed after stale_s without a scan; unframed, blind: at the first such scan
    noticed_s = at_s + (square.params.stale_s if fault == 'laser_frozen' else 0.2) + 0.5
    paused = [max(abs(v), abs(w)) for t, (v, w) in speeds if noticed_s <= t <= at_s + for_s]
    assert paused and max(paused) < 1e-6
    assert any(abs(v) > 0.05 for t, (v, w) in speeds if t < at_s)
    assert any(abs(v) > 0.05 for t, (v, w) in speeds if t > at_s + for_s + 0.5)
    assert runner.scorer.figures()['closure_error_m'] < 0.05


def test_a_square_in_open_space_where_one_scan_comes_runs_on_and_closes():
    """The Neato's driver publishes no scan identical to the one before: in open space (the
    empty world) one empty scan comes, and then none. That silence is not a laser that
    stopped: the square drives on without a pause and closes. An unframed scan after it is a
    fault again, and pauses the square as in a room."""
    from warmup_project.sim import faults
    for fault, paused_from_s in ((None, None), ('laser_frame', 4.5)):
        runner = Lockstep(load_world('empty'), {'seed': 1, 'faults': [
            faults.make_fault(fault, 4.0, 3.0)] if fault else []}, duration_s=60.0,
            score_config=score.ScoreConfig(task='square', side_m=1.0))
        scans, speeds = [], []
        runner.subscribers.setdefault('scan', []).append(scans.append)
        runner.probes.append(lambda r: speeds.append((r.core.now_s, r.core.robot.twist_mps_radps)))
        square = DriveSquare(io=runner.io)
        assert runner.run(square.run) == DONE
        runner.advance_to(runner.now_s() + 1.0)
        assert runner.scorer.figures()['closure_error_m'] < 0.05
        if fault is None:
            assert len(scans) == 1                  # the first sweep only
            moving = [t for t, (v, w) in speeds if max(abs(v), abs(w)) > 0.01]
            gaps = [b - a for a, b in zip(moving, moving[1:])]
            assert max(gaps) < 0.5, 'paused %.1f s' % max(gaps)   # only the corners' stops
        else:
            assert len(scans) == 3                  # empty, unframed, empty again
            paused = [max(abs(v), abs(w)) for t, (v, w) in speeds if paused_from_s <= t <= 7.0]
            assert paused and max(paused) < 1e-6


def test_a_square_with_no_laser_at_all_runs_on_odometry():
    from warmup_project.sim import faults
    runner = Lockstep(load_world('room'), {'seed': 1, 'faults': [
        faults.make_fault('laser_frozen', 0.0, 100.0)]}, duration_s=40.0,
        score_config=score.ScoreConfig(task='square', side_m=1.0))
    square = DriveSquare(io=runner.io, overrides={'fit_square': False})
    assert runner.run(square.run) == DONE
    runner.advance_to(runner.now_s() + 1.0)
    assert not square.laser_seen
    assert runner.scorer.figures()['closure_error_m'] < 0.05


def test_a_square_held_still_by_its_laser_too_long_is_given_up():
    """As a square blocked by something ahead is: after blocked_timeout_s (the state machine
    then goes back to following; a square must not hold it for good)."""
    from warmup_project.sim import faults
    at_s = 4.0
    runner = Lockstep(load_world('room'), {'seed': 1, 'faults': [
        faults.make_fault('laser_frozen', at_s, 30.0)]}, duration_s=60.0)
    square = DriveSquare(io=runner.io)
    assert runner.run(square.run) == DONE
    ended_s = runner.now_s()
    # frozen: noticed after stale_s, then blocked_timeout_s of standing still
    want_s = at_s + square.params.stale_s + square.params.blocked_timeout_s
    assert want_s - 0.5 <= ended_s <= want_s + 0.5
    assert not square.sequencer.done            # given up, not finished
