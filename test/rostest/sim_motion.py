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
# A motion is judged once the true speed is the command's (the wheels ramp at 2 m/s^2), over
# this much sim time, from the ground truth's own stamps: how long a command took to arrive
# (a few wall ms, many sim ticks at speed 5 on a busy machine) does not count
RATE_WINDOW_S = 1.0
RATE_TOL = 0.01                # the true speed within 1 % of the command
EXACT = 1e-6                   # exact sensors: speeds to the micro
REACH_WALL_S = 5.0             # a command's effect must show within this (wall)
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

    def wait_twist(self, linear_mps, angular_radps, tol=EXACT):
        """Until the true (v, w) is the given one (the command arrived, the wheels ramped)."""
        simtest.wait_until(lambda: all(abs(a - b) < tol for a, b in zip(
            self.truth.twist(), (linear_mps, angular_radps))), REACH_WALL_S,
            'true speed (%g, %g)' % (linear_mps, angular_radps))

    def rates_while(self, linear_mps, angular_radps):
        """Command a motion; the true (v, w) over RATE_WINDOW_S of ground truth (its stamps)
        once the wheels are up to speed; then stop and return ((v, w), the last true pose)."""
        self.cmd.publish(simtest.twist(linear_mps, angular_radps))
        self.wait_twist(linear_mps, angular_radps)
        self.truth.clear()
        simtest.sleep_sim(RATE_WINDOW_S)
        path = self.truth.path()
        self.cmd.publish(simtest.twist())
        (t0, x0, y0, yaw0), (t1, x1, y1, yaw1) = path[0], path[-1]
        dt = t1 - t0
        return (math.hypot(x1 - x0, y1 - y0) / dt, (yaw1 - yaw0) / dt), (x1, y1, yaw1)

    def test_ground_truth_follows_a_straight_command(self):
        (v, w), (x, y, yaw) = self.rates_while(0.2, 0.0)
        self.assertAlmostEqual(v, 0.2, delta=0.2 * RATE_TOL)
        self.assertAlmostEqual(w, 0.0, places=6)
        self.assertAlmostEqual(y, 0.0, places=6)
        self.assertAlmostEqual(yaw, 0.0, places=6)
        simtest.sleep_sim(0.5)
        x, y, yaw = self.truth.pose()
        ox, oy, oyaw = simtest.pose_of(self.odom.wait_for(self.odom.count() + 1))
        self.assertAlmostEqual(ox, x, places=3)      # exact odometry without noise

    def test_ground_truth_follows_a_turn(self):
        (v, w), (x, y, yaw) = self.rates_while(0.0, 1.0)
        self.assertAlmostEqual(w, 1.0, delta=RATE_TOL)
        self.assertAlmostEqual(math.hypot(x, y), 0.0, places=6)   # on the spot

    def test_keeps_the_last_command_until_a_zero_twist(self):
        self.cmd.publish(simtest.twist(0.1, 0.0))
        simtest.sleep_sim(1.0)
        v, _ = self.truth.twist()
        self.assertAlmostEqual(v, 0.1, places=6)
        self.cmd.publish(simtest.twist())
        self.wait_twist(0.0, 0.0)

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
        self.wait_twist(neato.MAX_LINEAR_MPS, 0.0)
        self.cmd.publish(simtest.twist(0.0, 1e6))
        self.wait_twist(0.0, neato.limit_twist(0.0, 1e6)[1], tol=1e-4)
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
