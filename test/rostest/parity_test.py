#!/usr/bin/python3
"""The same scene through ROS and through lockstep: the figures agree (parity.test).

ROS: a DriveSquare built in this node (RosIO), its commands through the transport into
neato_sim, judged by the score node. Lockstep: evaluate.episode.run_scene on the same scene
file and seed, in this process, no transport. Both go through the same controller class,
the same simulator core and the same scorer; what differs is the transport's timing (ROS
delivers each message a little late, and the control loop's phase against the simulator's
ticks differs), so the figures agree within tolerances, not exactly.
"""
import os
import sys
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project.controllers.base import DONE  # noqa: E402
from warmup_project.controllers.drive_square import DriveSquare  # noqa: E402
from warmup_project.evaluate.episode import run_scene  # noqa: E402
from warmup_project.evaluate.scene import load_scene  # noqa: E402

CLOSURE_TOL_M = 0.01            # the example: within 1 cm (five scenes agreed within
                                # 1.2 mm once the odometry's walk went by distance rolled)
CORNER_TOL_DEG = 2.5             # a stop seen 10 ms late under load turns a corner ~1.5 deg more
SIDE_TOL_M = 0.02
SETTLE_SIM_S = 1.0              # let the scorer see the robot at rest, as run_scene does


class ParityTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('parity_test')
        cls.seed = int(rospy.get_param('~seed'))
        cls.scene = load_scene(rospy.get_param('~scene'))
        simtest.wait_for_sim()
        rospy.wait_for_service('score/report', timeout=simtest.DEFAULT_WAIT_WALL_S)
        simtest.sleep_sim(0.5)
        square = DriveSquare(param_ns='~square/', overrides=cls.scene.params)
        cls.outcome = square.run()
        simtest.sleep_sim(SETTLE_SIM_S)
        cls.ros = simtest.score_report()
        cls.lockstep = run_scene(cls.scene, seed=cls.seed)['figures']
        # on stdout, so that the test's XML keeps the figures of every run
        print('PARITY_FIGURES %s ros %r lockstep %r' % (cls.scene.name, cls.ros, cls.lockstep))

    def test_both_finish_the_square(self):
        self.assertEqual(self.outcome, DONE)
        self.assertEqual(len(self.ros['corners_deg']), len(self.lockstep['corners_deg']))

    def test_closure_agrees(self):
        self.assertAlmostEqual(self.ros['closure_error_m'], self.lockstep['closure_error_m'],
                               delta=CLOSURE_TOL_M)

    def test_corners_and_sides_agree(self):
        for a, b in zip(self.ros['corners_deg'], self.lockstep['corners_deg']):
            self.assertAlmostEqual(a, b, delta=CORNER_TOL_DEG)
        for a, b in zip(self.ros['sides_m'], self.lockstep['sides_m']):
            self.assertAlmostEqual(a, b, delta=SIDE_TOL_M)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'parity', ParityTest)
