"""The simulator's fault schedule and what each fault does to a message (sim/faults.py)."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import yaw_from_quaternion
from warmup_project.sim import faults as F


def true_scan(value=1.0):
    r = np.full(neato.SCAN_BEAMS, value)
    return r


def schedule_with(*commands, now_s=0.0):
    s = F.FaultSchedule()
    for c in commands:
        s.command(now_s, c)
    s.update(now_s)
    return s


def corrupt(s, ranges=None, rng=None):
    return F.corrupt_scan(s, true_scan() if ranges is None else ranges,
                          neato.SCAN_ANGLE_MIN_RAD, neato.SCAN_INCREMENT_RAD, neato.LASER_FRAME,
                          0.0, rng or np.random.default_rng(0))


# --- grammar --------------------------------------------------------------------------------

def test_parse_name_only_duration_arg_and_defaults():
    assert F.parse_command('laser_blind') == ('laser_blind', None, None)
    assert F.parse_command('laser_nan 2.5 0.8') == ('laser_nan', '2.5', '0.8')
    f = F.make_fault(*(F.parse_command('laser_nan - 0.8')[:1]), start_s=1.0, duration_s='-',
                     arg='0.8')
    assert f.duration_s == F.FAULTS['laser_nan'].duration_s and f.arg == 0.8
    assert F.parse_command('  CLEAR ') == (F.CLEAR, None, None)


@pytest.mark.parametrize('text', ['', '   ', 'no_such_fault 1', 'laser_blind 1 2 3',
                                  'laser_blind abc', 'laser_blind -1', 'laser_blind nan',
                                  'laser_blind 0', 'laser_nan 1 1.5', 'laser_short 1 1',
                                  'laser_short 1 361', 'laser_short 1 36.5', 'bump_stuck 1 4',
                                  'bump_chatter 1 0', 'bump_chatter 3 1e-320',
                                  'clock_back - -3', 'laser_blind 1 7',
                                  'odom_spike - inf', 'clear now'])
def test_bad_commands_are_refused_with_fault_error(text):
    with pytest.raises(F.FaultError):
        F.FaultSchedule().command(0.0, text)


def test_non_string_command_refused():
    with pytest.raises(F.FaultError):
        F.parse_command(None)


def test_param_list_is_read_and_checked():
    faults = F.faults_from_param([{'at_s': 5, 'fault': 'laser_blind', 'duration_s': 2},
                                  {'at_s': 1.0, 'fault': 'odom_jump', 'arg': 0.5}])
    assert [f.name for f in faults] == ['laser_blind', 'odom_jump']
    assert faults[1].duration_s == F.INSTANT and faults[1].arg == 0.5
    assert F.faults_from_param(None) == []
    for bad in ('laser_blind', [{'fault': 'laser_blind'}], [{'at_s': 1, 'fault': 'x'}],
                [{'at_s': -1, 'fault': 'laser_blind'}], [{'at_s': 1, 'fault': 'laser_blind',
                                                          'when': 2}], [3]):
        with pytest.raises(F.FaultError):
            F.faults_from_param(bad)


def test_every_fault_has_a_working_default():
    for name in F.FAULTS:
        f = F.make_fault(name, 0.0)
        assert f.duration_s >= 0.0
        assert name in f.describe()


# --- timing ---------------------------------------------------------------------------------

def test_schedule_starts_and_ends_faults_on_time():
    s = F.FaultSchedule(F.faults_from_param([{'at_s': 2.0, 'fault': 'laser_blind',
                                              'duration_s': 1.0}]))
    assert s.update(1.99) == [] and s.active('laser_blind') is None
    started = s.update(2.0)
    assert [f.name for f in started] == ['laser_blind'] and s.active('laser_blind')
    assert s.any_active('laser') and not s.any_active('odom')
    s.update(2.99)
    assert s.active('laser_blind')
    s.update(3.0)
    assert s.active('laser_blind') is None and s.describe() == 'none'


def test_instant_faults_fire_once_and_do_not_stay_active():
    s = F.FaultSchedule()
    s.command(1.0, 'odom_reset')
    assert [f.name for f in s.update(1.0)] == ['odom_reset']
    assert s.update(1.1) == [] and s.active_names() == []


def test_same_fault_again_replaces_the_running_one_and_clear_ends_all():
    s = schedule_with('laser_nan 1 0.2', 'laser_nan 5 0.9', 'bump_stuck')
    assert s.active('laser_nan').arg == 0.9 and s.active('laser_nan').duration_s == 5.0
    s.command(0.5, 'clear')
    assert s.active_names() == []
    assert s.changed


def test_changed_flag_marks_starts_and_ends():
    s = F.FaultSchedule()
    s.changed = False
    s.command(0.0, 'laser_blind 1')
    s.update(0.0)
    assert s.changed
    s.changed = False
    s.update(0.5)
    assert not s.changed
    s.update(1.5)
    assert s.changed


# --- the laser ------------------------------------------------------------------------------

def test_no_fault_passes_the_scan_through():
    out = corrupt(F.FaultSchedule())
    assert out.frame_id == neato.LASER_FRAME and out.ranges.size == neato.SCAN_BEAMS
    assert out.angle_max == pytest.approx(neato.SCAN_ANGLE_MAX_RAD)
    assert np.all(out.ranges == 1.0)


def test_blind_scan_reads_nothing():
    out = corrupt(schedule_with('laser_blind'))
    assert np.all(out.ranges == 0.0)
    assert len(neato.scan_to_points(out.ranges, out.angle_min, out.angle_increment)) == 0


@pytest.mark.parametrize('name,check', [('laser_nan', np.isnan), ('laser_inf', np.isinf)])
def test_nan_and_inf_share(name, check):
    out = corrupt(schedule_with('%s 1 0.25' % name))
    assert check(out.ranges).sum() == round(0.25 * neato.SCAN_BEAMS)
    # the reader drops them and keeps the rest
    scan = neato.scan_to_points(out.ranges, out.angle_min, out.angle_increment)
    assert 0 < len(scan) < neato.SCAN_BEAMS


@pytest.mark.parametrize('beams', [360, 36])
def test_short_scan_has_consistent_angles_and_true_bearings(beams):
    ranges = np.arange(neato.SCAN_BEAMS, dtype=float) / 100.0 + 0.5   # range encodes the beam
    ranges[-1] = ranges[0]
    out = corrupt(schedule_with('laser_short 1 %d' % beams), ranges)
    assert out.ranges.size == beams
    assert out.angle_increment == pytest.approx(2 * math.pi / beams)
    assert out.angle_max == pytest.approx(out.angle_min + out.angle_increment * (beams - 1))
    for k in range(beams):
        true_beam = int(round(math.degrees(k * out.angle_increment))) % 360
        assert out.ranges[k] == pytest.approx(ranges[true_beam])
    scan = neato.scan_to_points(out.ranges, out.angle_min, out.angle_increment)
    assert len(scan) == beams      # no beam dropped as a repeat of the first


def test_frozen_and_wrong_frame():
    assert corrupt(schedule_with('laser_frozen')) is None
    assert corrupt(schedule_with('laser_frame')).frame_id == 'laser_link'
    assert corrupt(schedule_with('laser_frame 2 my_laser')).frame_id == 'my_laser'


def test_laser_faults_combine():
    out = corrupt(schedule_with('laser_short 1 36', 'laser_nan 1 0.5', 'laser_frame'))
    assert out.ranges.size == 36 and np.isnan(out.ranges).sum() == 18
    assert out.frame_id == 'laser_link'


# --- odometry -------------------------------------------------------------------------------

def test_spike_moves_one_message_sideways():
    s = schedule_with('odom_spike - 0.1')
    (x, y, q), tf_ok = F.odom_message_fields(s, 0.0, (1.0, 2.0, 0.0))
    assert (x, y) == pytest.approx((1.0, 2.1)) and tf_ok
    (x, y, q), _ = F.odom_message_fields(s, 0.05, (1.0, 2.0, 0.0))
    assert (x, y) == pytest.approx((1.0, 2.0))


def test_bad_quaternion_non_unit_then_nan():
    s = schedule_with('odom_bad_quat 2 3.0')
    (_, _, q), tf_ok = F.odom_message_fields(s, 0.5, (0.0, 0.0, 0.7))
    assert not tf_ok
    assert math.sqrt(sum(c * c for c in q)) == pytest.approx(3.0)
    assert yaw_from_quaternion(*q) == pytest.approx(0.7)
    (_, _, q), _ = F.odom_message_fields(s, 1.5, (0.0, 0.0, 0.7))
    assert all(math.isnan(c) for c in q)
    s.update(2.5)
    (_, _, q), tf_ok = F.odom_message_fields(s, 2.5, (0.0, 0.0, 0.7))
    assert tf_ok and yaw_from_quaternion(*q) == pytest.approx(0.7)


def test_jump_moves_along_the_heading():
    assert F.jumped_pose((1.0, 1.0, math.pi / 2), 0.3) == pytest.approx((1.0, 1.3, math.pi / 2))


# --- bump and clock --------------------------------------------------------------------------

def test_stuck_switch():
    s = schedule_with('bump_stuck 10 3')
    assert F.corrupt_bump(s, 1.0, neato.NO_BUMP) == (False, False, False, True)
    s.update(10.5)
    assert F.corrupt_bump(s, 10.5, neato.NO_BUMP) == (False,) * 4


def test_chatter_toggles_the_front_switches():
    s = schedule_with('bump_chatter 1 0.1')
    seen = [F.corrupt_bump(s, t, neato.NO_BUMP)[0] for t in np.arange(0.0, 0.8, 0.05)]
    assert seen.count(True) == seen.count(False) == 8
    assert F.corrupt_bump(s, 0.0, neato.NO_BUMP) == (True, False, True, False)


def test_real_contact_survives_the_faults():
    s = schedule_with('bump_chatter 1 0.1')
    assert F.corrupt_bump(s, 0.15, neato.Bump(False, True, False, False))[1]


def test_clock_back_never_reaches_zero():
    f = F.make_fault('clock_back', 0.0, arg=10.0)
    assert F.clock_back_ticks(f, 5000, 0.01) == 1000
    assert F.clock_back_ticks(f, 300, 0.01) == 299
    assert F.clock_back_ticks(f, 1, 0.01) == 0


def test_a_late_and_lossy_link_delays_keeps_order_and_loses_in_bursts():
    import numpy as np
    from warmup_project.sim.link import Link, LinkError
    link = Link(np.random.default_rng(3), delay_s=0.15, loss=0.1)
    sent = [k for k in range(20000) if link.send(0.01 * k, k)]
    assert link.due(0.01 * 14) == []                       # nothing before its delay
    got = link.due(1e9)
    assert got == sent                                      # in order, nothing invented
    lost = 1.0 - len(sent) / 20000.0
    assert 0.08 <= lost <= 0.12
    gaps = np.diff(sent)
    assert np.mean(gaps[gaps > 1] - 1) > 1.5                # lost in bursts, not one by one
    with pytest.raises(LinkError):
        Link(np.random.default_rng(), loss=1.0)
    # bursts of 3 lose 3 of every 4 at most: more was once taken and silently capped at 0.75
    with pytest.raises(LinkError):
        Link(np.random.default_rng(), loss=0.9)
    heavy = Link(np.random.default_rng(4), loss=0.75)
    sent = [k for k in range(20000) if heavy.send(0.0, k)]
    assert 0.72 <= 1.0 - len(sent) / 20000.0 <= 0.78


def test_the_link_bad_fault_delays_what_the_controllers_see():
    from warmup_project.sim.core import SimCore
    from warmup_project.world import world_from_dict
    world = world_from_dict({'robot': {'x': 0, 'y': 0, 'yaw': 0},
                             'walls': [[[-2, -2], [2, -2], [2, 2], [-2, 2], [-2, -2]]]})
    core = SimCore({'faults': [F.make_fault('link_bad', 1.0, 2.0, 0.2)], 'seed': 1},
                   world)
    lag = []
    for _ in range(300):
        for topic, msg in core.step():
            if topic == 'odom':
                lag.append((round(core.now_s, 2), round(core.now_s - msg.header.stamp.to_sec(), 2)))
    assert all(d == 0.0 for t, d in lag if t < 1.0)
    late = [d for t, d in lag if 1.3 <= t <= 3.0]
    assert late and all(abs(d - 0.2) < 0.011 for d in late)
    assert all(d == 0.0 for t, d in lag if t >= 3.3)
