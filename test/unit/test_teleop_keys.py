"""The teleop key map: what each key does to the command."""
import math

from warmup_project import neato
from warmup_project.control.teleop_keys import TeleopKeys


def test_keys_drive_turn_and_stop():
    keys = TeleopKeys(0.2, 1.0)
    assert keys.command() == (0, 0)
    keys.apply('i')
    assert keys.command() == (0.2, 0)
    keys.apply('j')
    assert keys.command() == (0, 1.0)
    keys.apply('o')
    assert keys.command() == (0.2, -1.0)
    keys.apply('k')
    assert keys.command() == (0, 0)


def test_speed_steps_stay_within_the_robot():
    keys = TeleopKeys(0.2, 1.0)
    keys.apply('i')
    for _ in range(50):
        keys.apply('q')
    assert math.isclose(keys.command()[0], neato.MAX_LINEAR_MPS)
    for _ in range(200):
        keys.apply('z')
    assert 0 < keys.command()[0] < 0.05


def test_quit_stops_and_unknown_keys_are_ignored():
    keys = TeleopKeys(0.2, 1.0)
    keys.apply('i')
    assert not keys.apply('#')
    assert keys.command() == (0.2, 0)
    keys.apply('\x03')
    assert keys.quit and keys.command() == (0, 0)


def _teleop_on_a_pty():
    import os
    import pty
    from warmup_project.controllers.teleop import Teleop
    from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
    from warmup_project.world import load_world
    quiet_ros_logging()
    import tty
    master, slave = pty.openpty()
    tty.setraw(slave)               # as run() sets it: keys come one by one, not by the line
    stream = os.fdopen(slave, 'rb', buffering=0)
    return Teleop(io=Lockstep(load_world('empty'), {'seed': 1}).io, stream=stream), master, stream


def test_an_arrow_key_is_no_key_and_a_lone_esc_quits():
    """An arrow sends Esc [ A at once: it once quit teleop (and teleop.launch with it)."""
    import os
    import time
    teleop, master, stream = _teleop_on_a_pty()
    try:
        os.write(master, b'\x1b[A')
        time.sleep(0.05)
        assert teleop.read_key() == ''
        assert teleop.read_key() is None
        os.write(master, b'\x1b[1;5Ck')          # Ctrl+right, then a stop key: the key is kept
        time.sleep(0.05)
        assert teleop.read_key() == '' and teleop.read_key() == 'k'
        os.write(master, b'\x1bxi')              # Alt+x, then i
        time.sleep(0.05)
        assert teleop.read_key() == '' and teleop.read_key() == 'i'
        os.write(master, b'i')
        time.sleep(0.05)
        assert teleop.read_key() == 'i'
        os.write(master, b'\x1b')
        time.sleep(0.05)
        assert teleop.read_key() == '\x1b'
    finally:
        os.close(master)
        stream.close()


def test_a_terminal_that_closes_reads_as_quit():
    import os
    import time
    teleop, master, stream = _teleop_on_a_pty()
    try:
        os.close(master)
        time.sleep(0.05)
        key = teleop.read_key()
        assert teleop.keys.apply(key) and teleop.keys.quit
        assert teleop.keys.command() == (0.0, 0.0)
    finally:
        stream.close()
