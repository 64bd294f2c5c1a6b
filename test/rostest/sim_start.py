#!/usr/bin/python3
"""neato_sim's start-up: the speed factor (launched at 10) really shortens wall time, and a bad
parameter or a broken world ends the node with a non-zero exit and a message naming it."""
import os
import subprocess
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
BROKEN = os.path.join(HERE, '..', 'data', 'worlds')
SPEED = 10.0
SIM_S = 3.0
# A loaded 2-core machine may run slower than asked; half the factor still proves the point
MIN_ACHIEVED = 0.5 * SPEED
RUN_SIM = 'from warmup_project.sim.node import main; main()'
START_WALL_S = 30


def run_sim(*args):
    """Run another neato_sim with these args; (exit code, output).

    Each run has its own node name: `_param:=value` stays on the parameter server.
    """
    run_sim.count += 1
    cmd = [sys.executable, '-c', RUN_SIM, '__name:=neato_sim_refused_%d' % run_sim.count] \
        + list(args)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=START_WALL_S, universal_newlines=True)
    return proc.returncode, proc.stdout


run_sim.count = 0


class TestStart(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_start')
        simtest.wait_for_sim()

    def test_speed_factor_shortens_wall_time(self):
        wall_s, sim_s = simtest.wall_seconds_for(SIM_S)
        self.assertGreaterEqual(sim_s, SIM_S)
        achieved = sim_s / wall_s
        self.assertGreater(achieved, MIN_ACHIEVED, 'achieved %.1fx of %gx' % (achieved, SPEED))
        self.assertLess(achieved, 1.5 * SPEED, 'achieved %.1fx of %gx' % (achieved, SPEED))

    def check_refused(self, args, *words):
        code, out = run_sim(*args)
        self.assertNotEqual(code, 0, out)
        for word in words:
            self.assertIn(word, out)

    def test_bad_params_are_fatal(self):
        self.check_refused(['_tick_s:=5'], '~tick_s')
        self.check_refused(['_no_return:=nan'], '~no_return')
        self.check_refused(['_seed:=-3'], '~seed')
        self.check_refused(['_speed:=fast'], '~speed')

    def test_broken_worlds_are_fatal(self):
        self.check_refused(['_world:=' + os.path.join(BROKEN, 'unknown_key.yaml')],
                           'unknown_key.yaml', 'wall')
        self.check_refused(['_world:=' + os.path.join(BROKEN, 'robot_in_wall.yaml')],
                           'robot_in_wall.yaml', 'robot')
        self.check_refused(['_world:=no_such_world'], 'no_such_world.yaml')


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'sim_start', TestStart)
