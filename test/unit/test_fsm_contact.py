"""The state machine in lockstep: a real contact from the side starts a square that is driven.

test/data/worlds/fsm_contact.yaml: a person walks into the robot's left, a little behind its
centre, and stays there (bumps_into_robot: the person waits while the robot is in the way). The
bump starts the square, whose first side leads away from them. The square once stood still
for good: the leg against the body's side read as something ahead (control.clearance's
sweep margin), so the square paused, gave up after its timeout, and nobody moved again.
"""
import math
import os

import pytest
import smach

from warmup_project import fsm
from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
from warmup_project.params import read_params
from warmup_project.world import load_world

quiet_ros_logging()
WORLD = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data', 'worlds',
                     'fsm_contact.yaml')
SIDE_M = 1.0                # the square's default side
RUN_S = 30.0


@pytest.fixture(autouse=True)
def quiet_smach():
    quiet = lambda *args: None      # noqa: E731
    smach.set_loggers(quiet, quiet, quiet, quiet)
    yield
    smach.set_loggers(print, print, print, print)


@pytest.mark.parametrize('seed', [0, 1])
def test_a_person_against_the_side_does_not_hold_the_square(seed):
    runner = Lockstep(load_world(WORLD), {'seed': seed}, duration_s=RUN_S)
    machine = fsm.WarmupMachine(read_params(fsm.PARAMS, runner.io.get_param), io=runner.io)
    path = []
    runner.probes.append(lambda r: path.append(
        (r.core.now_s, r.core.robot.pose.x, r.core.robot.pose.y, machine.state)))
    runner.run(machine.run)
    states = [m.data for _, m in runner.io.published.get('fsm/state', [])]
    assert 'DRIVE_SQUARE' in states, 'the contact did not start the square'
    square = [(x, y) for t, x, y, state in path if state == 'DRIVE_SQUARE']
    driven_m = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(square, square[1:]))
    far_m = max(math.hypot(x - square[0][0], y - square[0][1]) for x, y in square)
    assert driven_m > 3.5 * SIDE_M, 'drove %.2f m of the square' % driven_m
    assert far_m > 0.9 * SIDE_M * math.sqrt(2.0)    # it reached the far corner
