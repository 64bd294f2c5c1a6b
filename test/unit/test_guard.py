"""The command watchdog: forwards, clamps, times out, and respects the front bumper."""
import math

from hypothesis import given, strategies as st

from warmup_project import neato
from warmup_project.guard import CommandGuard, STOP

PRESSED = neato.Bump(True, False, False, False)


def test_forwards_and_clamps():
    g = CommandGuard(0.5)
    (v, w), why = g.on_command(0.0, 0.2, 0.0)
    assert (v, w) == (0.2, 0.0) and why is None
    (v, w), _ = g.on_command(0.1, 5.0, 0.0)
    assert math.isclose(v, neato.MAX_LINEAR_MPS)


def test_stops_once_when_commands_stop_coming():
    g = CommandGuard(0.5)
    assert g.on_tick(0.0) is None               # nothing sent yet: nothing to stop
    g.on_command(1.0, 0.2, 0.0)
    assert g.on_tick(1.4) is None
    assert g.on_tick(1.6) == STOP
    assert g.on_tick(1.7) is None               # said once
    g.on_command(2.0, 0.1, 0.0)
    assert g.on_tick(2.1) is None


def test_time_moving_backwards_does_not_stop_or_crash():
    g = CommandGuard(0.5)
    g.on_command(10.0, 0.2, 0.0)
    assert g.on_tick(0.1) is None               # a sim reset: the clock restarts
    assert g.on_tick(0.7) == STOP


def test_front_bump_stops_forward_motion_but_lets_it_back_off():
    g = CommandGuard(0.5)
    g.on_command(0.0, 0.2, 0.5)
    assert g.on_bump(PRESSED) == (0.0, 0.5)
    (v, _), why = g.on_command(0.1, 0.2, 0.0)
    assert v == 0.0 and 'bump' in why
    (v, _), _ = g.on_command(0.2, -0.1, 0.0)
    assert v == -0.1
    g.on_bump(neato.NO_BUMP)
    (v, _), _ = g.on_command(0.3, 0.2, 0.0)
    assert v == 0.2


@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(allow_nan=True,
                                                                 allow_infinity=True))
def test_any_command_comes_out_finite_and_within_limits(v, w):
    (lin, ang), _ = CommandGuard(0.5).on_command(0.0, v, w)
    left, right = neato.wheel_speeds(lin, ang)
    assert math.isfinite(lin) and math.isfinite(ang)
    assert max(abs(left), abs(right)) <= neato.MAX_WHEEL_MPS + 1e-9
