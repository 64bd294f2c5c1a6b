#!/usr/bin/python3
"""A controller killed with SIGKILL, with and without the command watchdog (guard_kill.test).

With cmd_guard: drive_square (remapped to publish cmd_vel_in) is SIGKILLed while driving a
side at full speed; by ground truth the robot is at rest (|v| < STOPPED_MPS) no later than
~timeout_s after the kill, plus the guard's check period, the wheels' ramp down and one
ground-truth period. Without it: drive_square publishes cmd_vel itself, is SIGKILLed, and the
robot is still driving DRIVES_ON_S later. Commands into the simulator: NaN and inf are refused
(the robot keeps its last valid command), the true state stays finite (a huge finite command
is the driver's to scale: sim_motion.py tests that).
"""
import math
import os
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project import neato  # noqa: E402
from warmup_project.sim.robot import WHEEL_ACCEL_MPS2  # noqa: E402

SIDE_M = 3.0                  # a long side: the kill comes well before the corner
MOVING_MPS = 0.25             # killed once it drives at least this fast
STOPPED_MPS = 0.01
GUARD_PERIOD_S = 1.0 / 20.0   # cmd_guard's ~rate_hz default
TRUTH_PERIOD_S = 0.05
RAMP_S = neato.MAX_LINEAR_MPS / WHEEL_ACCEL_MPS2
SLACK_S = 0.25                # the kill's sim instant is read from a clock message, and the
                              # guard's timer reads /clock too: each may be late by up to the
                              # simulator's pace_lag_s under load, once nobody commands
DRIVES_ON_S = 3.0
START_WALL_S = 40.0
BAD_COMMANDS = ((math.nan, 0.0), (0.0, math.inf), (-math.inf, 0.0), (math.nan, math.nan))


def start_drive_square(name, cmd_topic):
    cmd = ['rosrun', 'warmup_project', 'drive_square', '__name:=' + name,
           '_side_m:=%g' % SIDE_M, '_sides:=1', 'cmd_vel:=' + cmd_topic]
    return subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def node_pid(proc):
    """The controller's own process: rosrun execs the relay, which may exec python."""
    return proc.pid


class GuardKillTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('guard_kill_test')
        simtest.wait_for_sim()
        cls.truth = simtest.GroundTruth()
        cls.timeout_s = float(rospy.get_param('~timeout_s', 0.5))

    def setUp(self):
        simtest.reset_sim()
        simtest.sleep_sim(0.3)

    def speed(self):
        return abs(self.truth.twist()[0])

    def drive_and_kill(self, name, cmd_topic):
        proc = start_drive_square(name, cmd_topic)
        try:
            simtest.wait_until(lambda: self.speed() >= MOVING_MPS, START_WALL_S,
                               '%s driving at %.2f m/s' % (name, MOVING_MPS))
            simtest.sleep_sim(0.5)
            self.assertIsNone(proc.poll(), '%s ended before it was killed' % name)
            os.kill(node_pid(proc), signal.SIGKILL)
            t_kill = rospy.get_time()
            proc.wait(timeout=10.0)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        return t_kill

    def first_stop_after(self, t0):
        for _, m in self.truth.snapshot():
            t = m.header.stamp.to_sec()
            if t >= t0 and abs(m.twist.twist.linear.x) < STOPPED_MPS:
                return t
        return None

    def test_1_guard_stops_a_killed_controller(self):
        t_kill = self.drive_and_kill('ds_guarded', 'cmd_vel_in')
        bound_s = self.timeout_s + GUARD_PERIOD_S + RAMP_S + TRUTH_PERIOD_S + SLACK_S
        simtest.sleep_sim(bound_s + 1.0)
        t_stop = self.first_stop_after(t_kill)
        self.assertIsNotNone(t_stop, 'the robot never stopped after the kill')
        rospy.loginfo('guard_kill: with the guard (timeout %.2f s) the robot stopped %.3f s '
                      '(sim) after SIGKILL; bound %.3f s' % (self.timeout_s, t_stop - t_kill,
                                                             bound_s))
        self.assertLessEqual(t_stop - t_kill, bound_s)
        self.assertLess(self.speed(), STOPPED_MPS)

    def test_2_without_guard_the_robot_drives_on(self):
        t_kill = self.drive_and_kill('ds_unguarded', 'cmd_vel')
        simtest.sleep_sim(DRIVES_ON_S)
        v = self.speed()
        rospy.loginfo('guard_kill: without the guard, %.1f s after SIGKILL the robot still '
                      'drives at %.3f m/s' % (rospy.get_time() - t_kill, v))
        self.assertIsNone(self.first_stop_after(t_kill))
        self.assertGreater(v, MOVING_MPS)

    def test_3_sim_refuses_bad_commands(self):
        cmd = simtest.command_publisher('cmd_vel')
        cmd.publish(simtest.twist(0.2, 0.0))
        simtest.sleep_sim(1.0)
        for v, w in BAD_COMMANDS:
            cmd.publish(simtest.twist(v, w))
            simtest.sleep_sim(0.3)
            x, y, yaw = self.truth.pose()
            tv, tw = self.truth.twist()
            self.assertTrue(all(math.isfinite(a) for a in (x, y, yaw, tv, tw)),
                            'state not finite after (%r, %r)' % (v, w))
            self.assertAlmostEqual(tv, 0.2, delta=0.02, msg='(%r, %r) was not refused' % (v, w))
        cmd.publish(simtest.twist())
        simtest.sleep_sim(0.5)
        self.assertLess(self.speed(), STOPPED_MPS)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'guard_kill', GuardKillTest)
