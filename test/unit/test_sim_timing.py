"""The simulator's timing against the recordings (NEATO.md): the scan latency
(~scan_latency_s: a scan goes out that long after its sweep, `scan` stamped as it goes out, as
the driver stamps it, `stable_scan` with the sweep's time; 0.2 s in 2017, 0.3 to 0.4 s in
2018) and the sensor rate (~sensor_period_s: 20 Hz in 2017, about 5 to 7 Hz since)."""
from warmup_project.sim.core import SimCore
from warmup_project.world import load_world


def scans(latency_s, ticks=200):
    core = SimCore({'seed': 1, 'scan_latency_s': latency_s}, load_world('room'))
    out = []
    for _ in range(ticks):
        for topic, msg in core.step():
            if topic in ('scan', 'stable_scan'):
                out.append((round(core.published_s(), 3), topic,
                            round(msg.header.stamp.to_sec(), 3), tuple(msg.ranges)))
    return out


def test_without_latency_both_go_out_at_the_sweep_with_its_stamp():
    got = scans(0.0)
    assert all(sent == stamp for sent, _, stamp, _ in got)
    assert [g[0] for g in got[:4]] == [0.2, 0.2, 0.4, 0.4]


def test_a_late_scan_keeps_its_sweep_stamp_on_stable_scan_only():
    now, late = scans(0.0), scans(0.3)
    first = {topic: (sent, stamp, ranges) for sent, topic, stamp, ranges in late[:2]}
    assert first['scan'][:2] == (0.5, 0.5)              # out 0.3 s late, stamped then
    assert first['stable_scan'][:2] == (0.5, 0.2)       # out then, stamped at the sweep
    # the same sweep the robot made at 0.2 s (the same random draws)
    assert first['scan'][2] == first['stable_scan'][2] == now[0][3]


def test_the_sensors_go_out_at_their_period_and_ground_truth_at_20_hz():
    core = SimCore({'seed': 1, 'sensor_period_s': 0.2}, load_world('room'))
    counts = {}
    for _ in range(200):                     # 2 s
        for topic, _msg in core.step():
            counts[topic] = counts.get(topic, 0) + 1
    for topic in ('odom', 'tf', 'bump', 'accel', 'encoders'):
        assert counts[topic] == 10, topic
    assert counts['sim/ground_truth'] == 40 and counts['scan'] == 10


def test_a_press_shows_on_a_bump_message_at_any_sensor_period():
    # a press is held past one sensor period: at 0.2 s and slower, a 0.2 s press could fall
    # between two bump messages
    for period_s in (0.05, 0.2, 0.3, 0.5):
        for start in range(0, int(round(period_s / 0.01)) + 1):
            core = SimCore({'seed': 1, 'sensor_period_s': period_s}, load_world('room'))
            for _ in range(start):
                core.step()
            core.press_bump()
            seen = False
            for _ in range(int(round(period_s / 0.01)) + 25):
                for topic, msg in core.step():
                    seen = seen or (topic == 'bump' and msg.data[0] == 1 and msg.data[2] == 1)
            assert seen, (period_s, start)


def scan_times(world, ticks=300, **params):
    """The times (s) at which `scan` goes out over ticks, and whether each has a return."""
    core = SimCore(dict({'seed': 1}, **params), load_world(world))
    out = []
    for _ in range(ticks):
        for topic, msg in core.step():
            if topic == 'scan':
                out.append((round(core.published_s(), 3), any(r > 0.0 for r in msg.ranges)))
    return out


def test_the_neato_does_not_repeat_an_empty_scan_and_gazebo_does():
    # NEATO.md: a scan identical to the one before is not published. In open space (the empty
    # world: nothing within 5 m) that is every scan after the first; the course's Gazebo sends
    # them all
    assert scan_times('empty') == [(0.2, False)]
    assert len(scan_times('empty', profile='gazebo')) == 15
    # with returns, scans differ and all go out, also with noise off and the robot still
    for noise in (True, False):
        got = scan_times('room', noise=noise)
        assert len(got) == 15 and all(seen for _, seen in got)


def test_a_blind_laser_sends_one_empty_scan_then_none_until_it_sees_again():
    from warmup_project.sim import faults
    got = scan_times('room', ticks=500, faults=[faults.make_fault('laser_blind', 1.0, 2.0)])
    blind = [t for t, seen in got if not seen]
    assert blind == [1.2]                                   # the first blind sweep only
    assert [t for t, seen in got if seen and 1.0 < t < 3.0] == []
    assert [t for t, _ in got if t > 3.0] == [3.2, 3.4, 3.6, 3.8, 4.0, 4.2, 4.4, 4.6, 4.8, 5.0]


def test_each_blind_spell_and_a_reset_send_their_first_empty_scan():
    # the held-back state ends with a scan with returns, and with sim/reset (whose scans still
    # on their way out are dropped: the empty one they held back may never have gone out)
    from warmup_project.sim import faults
    got = scan_times('room', ticks=700, faults=[faults.make_fault('laser_blind', 1.0, 1.0),
                                                faults.make_fault('laser_blind', 4.0, 1.0)])
    assert [t for t, seen in got if not seen] == [1.2, 4.2]
    # with scan_latency_s 0.3 the sweep at 0.2 s goes out at 0.5 s: a reset at 0.3 s drops it,
    # and the sweep after the reset (0.4 s, out at 0.7 s) goes out in its place
    core = SimCore({'seed': 1, 'scan_latency_s': 0.3}, load_world('empty'))
    sent = []
    for tick in range(300):
        if tick == 30:
            core.reset()
        sent += [round(core.published_s(), 2) for topic, _ in core.step() if topic == 'scan']
    assert sent == [0.7]
