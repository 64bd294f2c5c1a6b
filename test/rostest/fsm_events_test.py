#!/usr/bin/python3
"""The state machine's edges: a real contact triggers the square like sim/press_bump does,
and so do the demo's two ways of pressing the bumper: rviz's Publish Point tool clicked on
the robot (a PointStamped on /clicked_point, what the tool sends) and the `b` key in the
terminal of bump_key (run in tmux, the key sent with send-keys); a shutdown in either state
stops the robot and ends the machine as 'preempted'.

The machine under test is started by this script (rosrun, a unique node name each), so that
it can be sent SIGINT as roslaunch or Ctrl-C would.
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PointStamped
from std_msgs.msg import Int8MultiArray, String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

STILL_MPS = 0.01
MOVING_MPS = 0.05
CRAWLING_MPS = 0.02         # DriveSquare crawls at 0.05 m/s with something beside its body
STOP_WITHIN_SIM_S = 0.5
PRESSED = [1, 0, 1, 0]          # sim/press_bump: both front switches (a contact closes one side)
PRESS_SEEN_WALL_S = 10.0
KEEP_AWAY_SIM_S = 2.0           # the person walks 0.5 m of the 1.6 m to the robot between resets
TMUX_WAIT_S = 30.0


class Machine(object):
    """rosrun warmup_project fsm with its own name and params; its output is kept."""

    def __init__(self, name, **params):
        args = ['rosrun', 'warmup_project', 'fsm', '__name:=' + name]
        args += ['_%s:=%s' % kv for kv in params.items()]
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     universal_newlines=True)

    def interrupt(self, timeout_wall_s=60):
        self.proc.send_signal(signal.SIGINT)
        out, _ = self.proc.communicate(timeout=timeout_wall_s)
        return self.proc.returncode, out

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


class FsmEventsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        simtest.wait_for_sim()
        cls.truth = simtest.GroundTruth()
        cls.states = simtest.Recorder('fsm/state', String)
        cls.bumps = simtest.Recorder('bump', Int8MultiArray, queue_size=1000)

    def state(self):
        msg = self.states.latest()
        return msg.data if msg else None

    def wait_state(self, name, timeout_wall_s=60):
        simtest.wait_until(lambda: self.state() == name, timeout_wall_s, 'fsm state ' + name)

    def speed(self):
        v, w = self.truth.twist()
        return abs(v) + abs(w) * 0.124

    def shutdown_in(self, initial_state):
        simtest.reset_sim()
        self.states.clear()
        m = Machine('fsm_shutdown_' + initial_state.lower(), initial_state=initial_state,
                    status_period_s=0)
        try:
            self.wait_state(initial_state)
            if initial_state == 'DRIVE_SQUARE':
                simtest.wait_until(lambda: self.speed() > MOVING_MPS, 30, 'the square to start')
            else:
                simtest.sleep_sim(2.0)
            code, out = m.interrupt()
        finally:
            m.kill()
        simtest.sleep_sim(STOP_WITHIN_SIM_S)
        self.assertLess(self.speed(), STILL_MPS, 'the robot kept moving after the shutdown')
        self.assertIn('outcome preempted', out)
        self.assertEqual(code, 0, out[-2000:])
        self.assertEqual(self.state(), 'PREEMPTED')

    def test_shutdown_while_following(self):
        self.shutdown_in('PERSON_FOLLOW')

    def test_shutdown_while_drawing_the_square(self):
        self.shutdown_in('DRIVE_SQUARE')

    def test_real_contact_triggers_the_square(self):
        simtest.reset_sim()
        self.states.clear()
        self.bumps.clear()
        m = Machine('fsm_contact', status_period_s=0)
        try:
            self.wait_state('PERSON_FOLLOW')
            # the person walks from the start again now that the machine runs: a node slow to
            # start must not find them already pressing against the robot (a switch closed
            # when a run begins is not taken as a press)
            simtest.reset_sim()
            self.wait_state('DRIVE_SQUARE', 120)
            pressed = [msg.data for _, msg in self.bumps.snapshot() if any(msg.data)]
            self.assertTrue(pressed, 'DRIVE_SQUARE without a bump switch closing')
            self.assertTrue(any(d[1] or d[0] for d in pressed),
                            'the person came from the left: a left switch should close')
            # the person stays against the robot's side: the square's first side leads away
            # from them (unit test: test_fsm_contact.py)
            simtest.wait_until(lambda: abs(self.truth.twist()[0]) > CRAWLING_MPS, 30,
                               'the square to start driving')
        finally:
            m.interrupt()
            m.kill()

    def follow_with_the_person_away(self, timeout_wall_s=60):
        """Wait for the machine to follow, with the sim reset every KEEP_AWAY_SIM_S: the
        person walks into the robot about 6.5 s after a reset (fsm_contact.yaml), and a
        machine slow to start (seconds of wall time on a loaded machine) must not find them
        there: their contact, not the press, would start the square."""
        deadline = time.time() + timeout_wall_s
        reset_at = None
        while self.state() != 'PERSON_FOLLOW':
            now = rospy.get_time()
            if reset_at is None or now < reset_at or now - reset_at > KEEP_AWAY_SIM_S:
                simtest.reset_sim()
                reset_at = rospy.get_time()
            if time.time() > deadline:
                raise AssertionError('timed out after %.0f s (wall) waiting for fsm state '
                                     'PERSON_FOLLOW' % timeout_wall_s)
            time.sleep(simtest.POLL_WALL_S)

    def press_starts_the_square(self, name, press):
        """Start a machine, press the bumper with press(), and see the square begin on a
        both-front-switches press (not the world's contact, which closes one side)."""
        simtest.reset_sim()
        self.states.clear()
        self.bumps.clear()
        m = Machine(name, status_period_s=0)
        try:
            self.follow_with_the_person_away()
            self.bumps.clear()
            simtest.reset_sim()         # the person back at the start, 2 m away
            press()
            self.wait_state('DRIVE_SQUARE', PRESS_SEEN_WALL_S)

            def presses():
                return [list(msg.data) for _, msg in self.bumps.snapshot() if any(msg.data)]
            # the bump topic reaches this test and the machine separately: wait for it here
            simtest.wait_until(lambda: presses(), PRESS_SEEN_WALL_S, 'the press on /bump')
            self.assertEqual(presses()[0], PRESSED, 'the square began on something else '
                             'than the press: %s' % presses())
        finally:
            m.interrupt()
            m.kill()

    def test_a_click_on_the_robot_starts_the_square(self):
        # connected before the person walks again: at speed 4 a second of wall time spent
        # connecting let the person reach the robot, whose contact started the square first
        pub = rospy.Publisher('/clicked_point', PointStamped, queue_size=1, latch=True)
        simtest.wait_until(lambda: pub.get_num_connections() > 0, 10, 'neato_sim to listen')

        def click():
            x, y, _ = self.truth.pose()
            msg = PointStamped()
            msg.header.frame_id, msg.header.stamp = 'world', rospy.Time.now()
            msg.point.x, msg.point.y = x, y
            pub.publish(msg)
        self.press_starts_the_square('fsm_click', click)

    def test_b_in_the_demo_terminal_starts_the_square(self):
        socket = 'warmup_test_%d' % os.getpid()
        tmux = ['tmux', '-L', socket]
        env = dict(os.environ)
        subprocess.check_call(tmux + ['new-session', '-d', '-s', 'demo', '-x', '120', '-y', '20',
                                      'rosrun warmup_project bump_key __name:=bump_key_test'],
                              env=env)
        try:
            def screen():
                return subprocess.run(tmux + ['capture-pane', '-p', '-t', 'demo'],
                                      stdout=subprocess.PIPE, universal_newlines=True).stdout

            simtest.wait_until(lambda: 'press b' in screen(), TMUX_WAIT_S,
                               'bump_key to say it listens')

            def key():
                subprocess.check_call(tmux + ['send-keys', '-t', 'demo', 'b'])
                time.sleep(0.2)
            self.press_starts_the_square('fsm_key', key)
            self.assertIn('front switches closed', screen())
        finally:
            subprocess.call(tmux + ['kill-server'], stderr=subprocess.DEVNULL)


if __name__ == '__main__':
    rospy.init_node('fsm_events_test')
    rostest.rosrun('warmup_project', 'fsm_events_test', FsmEventsTest)
