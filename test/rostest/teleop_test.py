#!/usr/bin/python3
"""Teleop in a real terminal (tmux), against the simulator, judged by ground truth.

Keys are typed with tmux send-keys; the robot must drive on `i`, stop on `k`, turn on `j`,
stop when teleop quits on Ctrl-C while moving (its zero Twist on exit), and the terminal
must be back in canonical mode afterwards.
"""
import os
import shutil
import subprocess
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

LINEAR_MPS = 0.2            # teleop's default ~linear_mps
ANGULAR_RADPS = 1.0         # and ~angular_radps
SPEED_TOL = 0.03
SETTLE_SIM_S = 1.5
STILL_MPS = 0.01


class Tmux(object):
    """One private tmux server (its own socket) holding one shell window."""

    def __init__(self):
        self.socket = 'warmup_teleop_%d' % os.getpid()
        self.run('new-session', '-d', '-s', 'teleop', '-x', '120', '-y', '40', 'bash --norc')

    def run(self, *args):
        return subprocess.run(['tmux', '-L', self.socket] + list(args), check=True,
                              stdout=subprocess.PIPE, universal_newlines=True).stdout

    def keys(self, *keys):
        self.run('send-keys', '-t', 'teleop', *keys)

    def screen(self):
        return self.run('capture-pane', '-p', '-t', 'teleop')

    def wait_for(self, text, timeout_wall_s=30.0):
        simtest.wait_until(lambda: text in self.screen(), timeout_wall_s,
                           '%r in the terminal' % text)

    def close(self):
        subprocess.call(['tmux', '-L', self.socket, 'kill-server'])


class TeleopTest(unittest.TestCase):
    def test_keys_drive_the_robot_and_quitting_stops_it(self):
        self.assertIsNotNone(shutil.which('tmux'), 'tmux is not installed')
        simtest.wait_for_sim()
        truth = simtest.GroundTruth()
        term = Tmux()
        try:
            term.keys('rosrun warmup_project teleop; echo TELEOP_EXIT=$?', 'Enter')
            term.wait_for('Ctrl-C')                      # its help is on the screen
            time.sleep(1.0)                              # connected to cmd_vel
            term.keys('i')
            simtest.sleep_sim(SETTLE_SIM_S)
            v, w = truth.twist()
            self.assertAlmostEqual(v, LINEAR_MPS, delta=SPEED_TOL)
            term.keys('k')
            simtest.sleep_sim(SETTLE_SIM_S)
            v, w = truth.twist()
            self.assertLess(abs(v) + abs(w), STILL_MPS)
            term.keys('j')
            simtest.sleep_sim(SETTLE_SIM_S)
            v, w = truth.twist()
            self.assertAlmostEqual(w, ANGULAR_RADPS, delta=SPEED_TOL * 5)
            term.keys('i')
            simtest.sleep_sim(SETTLE_SIM_S)
            term.keys('C-c')
            term.wait_for('TELEOP_EXIT=0')
            simtest.sleep_sim(SETTLE_SIM_S)
            v, w = truth.twist()
            self.assertLess(abs(v) + abs(w), STILL_MPS, 'teleop quit and left the robot driving')
            term.keys('stty -a | tr " " "\\n" | grep -x -- "-\\?icanon"', 'Enter')
            time.sleep(1.0)
            lines = term.screen().split('\n')
            self.assertIn('icanon', [l.strip() for l in lines],
                          'the terminal was left in raw mode:\n' + '\n'.join(lines[-10:]))
        finally:
            term.close()


if __name__ == '__main__':
    rospy.init_node('teleop_test')
    rostest.rosrun('warmup_project', 'teleop_test', TeleopTest)
