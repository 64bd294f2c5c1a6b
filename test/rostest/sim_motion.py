#!/usr/bin/python3
"""neato_sim with exact sensors in the posts world (test/data/worlds/posts.yaml):
the scan convention, ground truth against commanded motion, contact and bump switches,
press_bump, sim/reset, reset_odom, refused commands."""
import math
import os
import sys
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Int8MultiArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project import neato  # noqa: E402

ROBOT_RADIUS_M = 0.165
POST_RADIUS_M = 0.05
FRONT_POST_X_M = 0.8984
# (index, range from the laser to the post's surface) for the four posts
POSTS = [(0, 1.0 - POST_RADIUS_M), (90, 1.0 - POST_RADIUS_M), (180, 2.0 - POST_RADIUS_M),
         (270, 1.5 - POST_RADIUS_M)]
# The wheels ramp at 2 m/s^2: a start from rest loses v^2 / (2 a) of distance
RAMP_LOSS = lambda v: v * v / (2 * 2.0)  # noqa: E731
# Commands reach the sim within a few ms of wall time, i.e. a few sim ticks at speed 5
TIMING_M = 0.02
TIMING_RAD = 0.05
# ~pace_lag_s (0.25 in the .test, speed 5): a driver commanding every PACE_PERIOD_WALL_S wall s
# holds the clock to about pace_lag_s sim s per command, 1 sim s per wall s, not 5
PACE_LAG_S = 0.25
PACE_PERIOD_WALL_S = 0.25
PACE_COMMANDS = 12


class TestMotion(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_motion')
        simtest.wait_for_sim()
        cls.truth = simtest.GroundTruth()
        cls.odom = simtest.Recorder('odom', Odometry)
        cls.bump = simtest.Recorder('bump', Int8MultiArray)
        cls.scan = simtest.Recorder('scan', LaserScan)
        cls.cmd = simtest.command_publisher()

    def setUp(self):
        simtest.reset_sim()
        simtest.sleep_sim(0.3)

    def test_scan_convention(self):
        self.scan.clear()
        ranges = self.scan.wait_for(1).ranges
        for index, expected in POSTS:
            self.assertAlmostEqual(ranges[index], expected, delta=0.002, msg='index %d' % index)
        hits = [i for i, r in enumerate(ranges[:360]) if r > 0.0]
        near = lambda i: min(min(abs(i - j), 360 - abs(i - j)) for j, _ in POSTS) <= 4  # noqa: E731
        self.assertTrue(all(near(i) for i in hits), hits)

    def test_ground_truth_follows_a_straight_command(self):
        simtest.drive(self.cmd, 0.2, 0.0, 2.0)
        simtest.sleep_sim(0.5)
        x, y, yaw = self.truth.pose()
        self.assertAlmostEqual(x, 0.4 - RAMP_LOSS(0.2), delta=TIMING_M)
        self.assertAlmostEqual(y, 0.0, places=6)
        self.assertAlmostEqual(yaw, 0.0, places=6)
        ox, oy, oyaw = simtest.pose_of(self.odom.wait_for(self.odom.count() + 1))
        self.assertAlmostEqual(ox, x, places=3)      # exact odometry without noise

    def test_ground_truth_follows_a_turn(self):
        simtest.drive(self.cmd, 0.0, 1.0, math.pi / 2)
        simtest.sleep_sim(0.5)
        x, y, yaw = self.truth.pose()
        self.assertAlmostEqual(yaw, math.pi / 2, delta=TIMING_RAD)
        self.assertAlmostEqual(math.hypot(x, y), 0.0, places=6)

    def test_keeps_the_last_command_until_a_zero_twist(self):
        self.cmd.publish(simtest.twist(0.1, 0.0))
        simtest.sleep_sim(1.0)
        v, _ = self.truth.twist()
        self.assertAlmostEqual(v, 0.1, places=6)
        self.cmd.publish(simtest.twist())
        simtest.sleep_sim(0.3)
        self.assertAlmostEqual(self.truth.twist()[0], 0.0, places=6)

    def test_contact_stops_the_robot_and_closes_front_switches(self):
        self.cmd.publish(simtest.twist(0.3, 0.0))
        simtest.sleep_sim(4.0)
        x, _, _ = self.truth.pose()
        self.assertAlmostEqual(x, FRONT_POST_X_M - POST_RADIUS_M - ROBOT_RADIUS_M, delta=0.005)
        self.assertEqual(list(self.bump.wait_for(self.bump.count() + 1).data), [1, 0, 1, 0])
        self.cmd.publish(simtest.twist(-0.2, 0.0))
        simtest.sleep_sim(0.5)
        self.cmd.publish(simtest.twist())
        self.assertEqual(list(self.bump.wait_for(self.bump.count() + 1).data), [0, 0, 0, 0])

    def test_press_bump(self):
        self.bump.clear()
        self.assertTrue(simtest.press_bump().success)
        simtest.sleep_sim(0.6)
        data = [list(m.data) for _, m in self.bump.snapshot()]
        pressed = [d for d in data if d == [1, 0, 1, 0]]
        self.assertTrue(3 <= len(pressed) <= 5, data)     # 0.2 s at 20 Hz
        self.assertEqual(data[-1], [0, 0, 0, 0])
        self.assertEqual(self.truth.pose()[:2], (0.0, 0.0))

    def test_reset_and_reset_odom(self):
        simtest.drive(self.cmd, 0.2, 0.5, 1.5)
        simtest.sleep_sim(0.5)       # the wheels ramp down to rest
        simtest.reset_odom()
        simtest.sleep_sim(0.2)
        ox, oy, _ = simtest.pose_of(self.odom.wait_for(self.odom.count() + 1))
        self.assertEqual((round(ox, 6), round(oy, 6)), (0.0, 0.0))
        self.cmd.publish(simtest.twist(0.1, 0.0))
        simtest.sleep_sim(0.5)
        simtest.reset_sim()
        simtest.sleep_sim(0.5)
        self.assertEqual(self.truth.pose(), (0.0, 0.0, 0.0))
        self.assertEqual(self.truth.twist(), (0.0, 0.0))      # the command was zeroed
        self.assertEqual(simtest.pose_of(self.odom.wait_for(self.odom.count() + 1))[:2],
                         (0.0, 0.0))

    def test_refuses_non_finite_and_scales_huge_commands(self):
        self.cmd.publish(simtest.twist(0.1, 0.0))
        simtest.sleep_sim(0.3)
        for bad in (simtest.twist(float('nan'), 0.0), simtest.twist(0.0, float('inf'))):
            self.cmd.publish(bad)
        simtest.sleep_sim(0.5)
        x, y, yaw = self.truth.pose()
        self.assertTrue(all(math.isfinite(v) for v in (x, y, yaw)))
        self.assertAlmostEqual(self.truth.twist()[0], 0.1, places=6)   # still the last good one
        # a finite command, however large, is the driver's: wheel speeds scaled down together
        self.cmd.publish(simtest.twist(1e6, 0.0))
        simtest.sleep_sim(1.0)
        self.assertAlmostEqual(self.truth.twist()[0], neato.MAX_LINEAR_MPS, places=6)
        self.cmd.publish(simtest.twist(0.0, 1e6))
        simtest.sleep_sim(1.0)
        v, w = self.truth.twist()
        self.assertAlmostEqual(v, 0.0, places=6)
        self.assertAlmostEqual(w, neato.limit_twist(0.0, 1e6)[1], places=4)
        self.cmd.publish(simtest.twist())

    def test_holds_the_clock_for_a_late_driver_and_not_for_a_silent_one(self):
        self.cmd.publish(simtest.twist())
        t0, wall0 = rospy.get_time(), time.monotonic()
        for _ in range(PACE_COMMANDS):
            time.sleep(PACE_PERIOD_WALL_S)
            self.cmd.publish(simtest.twist())
        sim_s, wall_s = rospy.get_time() - t0, time.monotonic() - wall0
        # the sim waits whenever the latest command is PACE_LAG_S old: at most that, plus a
        # few ticks, per command (free-running it would be 5x the wall time)
        self.assertLess(sim_s, (PACE_COMMANDS + 1) * (PACE_LAG_S + 0.05),
                        '%.2f sim s in %.2f wall s' % (sim_s, wall_s))
        # a driver gone silent holds the clock once (~pace_wait_s), then it runs free again
        t1 = rospy.get_time()
        time.sleep(2.0)
        self.assertGreater(rospy.get_time() - t1, 3.0, 'the clock stayed held')


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'sim_motion', TestMotion)
