"""tools/run_tests.py's queue: rostests side by side, never two heavy ones at once."""
import importlib.util
import os
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_spec = importlib.util.spec_from_file_location('run_tests',
                                               os.path.join(ROOT, 'tools', 'run_tests.py'))
run_tests = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(run_tests)


def run(name):
    return (name, None, name)


def test_a_heavy_rostest_waits_for_the_other_heavy_one_and_a_light_one_goes_first():
    queue = run_tests._Queue([run('fault_matrix_a.test'), run('sim_start.test'),
                              run('teleop.test')])
    first = queue.take()
    assert first[0] == 'fault_matrix_a.test'
    assert queue.take()[0] == 'teleop.test'        # the heavy sim_start waits
    got = []
    waiter = threading.Thread(target=lambda: got.append(queue.take()))
    waiter.start()
    waiter.join(0.2)
    assert waiter.is_alive() and not got           # still waiting for the fault matrix
    queue.done(first)
    waiter.join(5.0)
    assert got and got[0][0] == 'sim_start.test'
    queue.done(got[0])
    assert queue.take() is None                    # nothing left


def test_the_longest_start_first_and_the_unit_tier_counts_as_heavy():
    names = ['compat_wall_neato.test', 'fault_matrix_fsm.test', 'fsm.test',
             'fault_matrix_obstacle_avoid.test']
    order = sorted(names, key=run_tests._rank)
    assert order == ['fault_matrix_obstacle_avoid.test', 'fsm.test', 'fault_matrix_fsm.test',
                     'compat_wall_neato.test']
    assert run_tests._heavy(run_tests.UNIT) and not run_tests._heavy('fsm.test')


def test_a_run_that_raises_is_counted_failed_and_the_others_still_run(monkeypatch):
    def fake(name, seed, label, *args):
        if 'gazebo' in name:
            raise UnicodeDecodeError('utf-8', b'\xff', 0, 1, 'bad log')
        return 3, 0, 0, []
    monkeypatch.setattr(run_tests, 'run_one', fake)
    passed, failed, skipped, names = run_tests.run_rostests('compat_square', jobs=2)
    assert (passed, failed, skipped) == (3, 1, 0)
    assert len(names) == 1 and 'compat_square_gazebo.test' in names[0]


UNIT_XML = '''<?xml version="1.0"?><testsuites><testsuite name="pytest">
<testcase classname="a" name="t1"/><testcase classname="a" name="t2"/></testsuite></testsuites>
'''


def test_a_unit_tier_that_dies_is_a_failure_not_the_last_runs_results(monkeypatch, tmp_path):
    """pytest that dies before its XML (a broken conftest) once counted the last run's XML,
    and a green line; an exit status other than 0 or 1 fails the tier whatever the XML says."""
    monkeypatch.setattr(run_tests, 'ARTIFACTS', str(tmp_path))
    xml = tmp_path / 'unit.xml'
    xml.write_text(UNIT_XML)                       # the last run's
    monkeypatch.setattr(run_tests.subprocess, 'call', lambda *a, **k: 4)
    passed, failed, _, names = run_tests.run_unit()
    assert (passed, failed) == (0, 1) and 'did not run' in names[0]

    def writes_then_fails(*args, **kwargs):
        xml.write_text(UNIT_XML)
        return 3                                    # pytest's internal error
    monkeypatch.setattr(run_tests.subprocess, 'call', writes_then_fails)
    passed, failed, _, names = run_tests.run_unit()
    assert (passed, failed) == (2, 1) and 'exit 3' in names[0]

    def writes_and_passes(*args, **kwargs):
        xml.write_text(UNIT_XML)
        return 0
    monkeypatch.setattr(run_tests.subprocess, 'call', writes_and_passes)
    assert run_tests.run_unit()[:2] == (2, 0)
