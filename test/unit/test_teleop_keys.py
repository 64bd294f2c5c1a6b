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
