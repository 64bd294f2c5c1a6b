#!/usr/bin/python3
"""DriveSquare in the simulator, judged by the scorer from ground truth.

Acceptance (issue 3): closure error <= 5 cm, every corner 90 +- 3 degrees, every side
1 m +- 5 cm, done within 1.5 x the time the robot's speed limits allow (4 sides at
0.3 m/s plus 4 quarter turns at neato.MAX_ANGULAR_RADPS), no bump. Also: the node ends by
itself when done (roslaunch of drive_square.launch exits 0), and a DriveSquare built
in-process the way the state machine builds it (param_ns '~square/') runs, resets and
runs again.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from nav_msgs.msg import Odometry  # noqa: E402

from warmup_project import neato  # noqa: E402
from warmup_project.geometry import wrap_angle  # noqa: E402

SIDE_M = 1.0
SIDES = 4
CLOSURE_M = 0.05
ODOM_CLOSURE_M = 0.02             # by the robot's own odometry
ODOM_HEADING_DEG = 1.5
CORNER_DEG, CORNER_TOL_DEG = 90.0, 3.0
SIDE_TOL_M = 0.05
IDEAL_S = SIDES * SIDE_M / neato.MAX_LINEAR_MPS + SIDES * (0.5 * math.pi) / neato.MAX_ANGULAR_RADPS
TIME_FACTOR = 1.5
SQUARE_WALL_TIMEOUT_S = 40.0     # the whole square, wall time, with the simulator at ~4x
SETTLE_SIM_S = 1.0               # let the scorer see the robot at rest after the end
REENTRANT = {'side_m': 0.3, 'sides': 2}
MOVED_M = 0.4                    # two 0.3 m sides: the true path is at least this long


class TestDriveSquare(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('drive_square_test')
        simtest.wait_for_sim()
        rospy.wait_for_service('score/report', timeout=simtest.DEFAULT_WAIT_WALL_S)
        simtest.sleep_sim(0.5)              # the scorer has seen the robot at rest
        cls.odom = simtest.Recorder('odom', Odometry, queue_size=1000)
        simtest.sleep_sim(0.2)
        cls.log = tempfile.NamedTemporaryFile('w+', prefix='drive_square_launch_', suffix='.log',
                                              delete=False)
        # the launch file by its full path: a package-relative look-up walks the whole package
        # tree, which the catkin workspace's symlink back to the checkout makes ambiguous
        launch = os.path.join(rospkg.RosPack().get_path('warmup_project'), 'launch',
                              'drive_square.launch')
        cmd = ['roslaunch', launch, 'sim:=false',
               'side_m:=%g' % SIDE_M, 'sides:=%d' % SIDES]
        start = time.time()
        proc = subprocess.Popen(cmd, stdout=cls.log, stderr=subprocess.STDOUT)
        try:
            cls.rc = proc.wait(timeout=SQUARE_WALL_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            proc.terminate()
            proc.wait(timeout=10.0)
            cls.rc = None
        cls.wall_s = time.time() - start
        simtest.sleep_sim(SETTLE_SIM_S)
        cls.fig = simtest.score_report()
        path = [simtest.pose_of(m) for _, m in cls.odom.snapshot()]
        cls.odom.unregister()
        # what the robot itself believes: its closure and heading by odometry
        cls.odom_closure_m = math.hypot(path[-1][0] - path[0][0], path[-1][1] - path[0][1])
        cls.odom_heading_deg = math.degrees(wrap_angle(path[-1][2] - path[0][2]))
        rospy.loginfo('drive_square figures (seed %s, %.1f s wall): %s; by odometry: closure '
                      '%.4f m, heading %.2f deg' % (rospy.get_param('~seed', '?'), cls.wall_s,
                                                    json.dumps(cls.fig), cls.odom_closure_m,
                                                    cls.odom_heading_deg))

    def launch_log(self):
        self.log.seek(0)
        return self.log.read()[-3000:]

    def test_node_ends_when_done(self):
        self.assertEqual(self.rc, 0, 'drive_square.launch did not end by itself within %.0f s '
                         'wall (rc %r); its log:\n%s' % (SQUARE_WALL_TIMEOUT_S, self.rc,
                                                         self.launch_log()))

    def test_closure_by_odometry(self):
        """The controller's own part: the square closes on the odometry it is given."""
        self.assertLessEqual(self.odom_closure_m, ODOM_CLOSURE_M)
        self.assertLessEqual(abs(self.odom_heading_deg), ODOM_HEADING_DEG)

    def test_closure(self):
        self.assertLessEqual(self.fig['closure_error_m'], CLOSURE_M, self.fig)

    def test_corners(self):
        corners = self.fig['corners_deg']
        self.assertEqual(len(corners), SIDES, self.fig)
        for c in corners:
            self.assertAlmostEqual(c, CORNER_DEG, delta=CORNER_TOL_DEG, msg=self.fig)

    def test_sides(self):
        sides = self.fig['sides_m']
        self.assertEqual(len(sides), SIDES, self.fig)
        for s in sides:
            self.assertAlmostEqual(s, SIDE_M, delta=SIDE_TOL_M, msg=self.fig)

    def test_time(self):
        self.assertGreater(self.fig['square_time_s'], 0.0, self.fig)
        self.assertLessEqual(self.fig['square_time_s'], TIME_FACTOR * IDEAL_S, self.fig)

    def test_no_bump(self):
        self.assertEqual(self.fig['bumps'], 0, self.fig)
        self.assertEqual(self.fig['contact_s'], 0.0, self.fig)

    def test_zz_reentrant_in_process(self):
        """As the state machine uses it: built under '~square/', run, reset, run again."""
        from warmup_project.controllers.base import DONE
        from warmup_project.controllers.drive_square import DriveSquare
        truth = simtest.GroundTruth()
        ctl = DriveSquare(param_ns='~square/', overrides=REENTRANT)
        try:
            for _ in range(2):
                truth.clear()
                ctl.reset()
                self.assertEqual(ctl.run(), DONE)
                self.assertGreater(truth.path_length_m(), MOVED_M)
        finally:
            ctl.close()
            truth.unregister()


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'drive_square', TestDriveSquare)
