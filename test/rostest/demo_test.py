#!/usr/bin/python3
"""The demo tells its whole story by itself (demo.test): within STORY_SIM_S of sim time the
state machine goes PERSON_FOLLOW -> DRIVE_SQUARE -> PERSON_FOLLOW, pressed only by the
world's scripted tap, and the robot touches nothing while the square is driven."""
import os
import sys
import unittest

import rospy
import rostest
from std_msgs.msg import Int8MultiArray, String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

STORY = ['PERSON_FOLLOW', 'DRIVE_SQUARE', 'PERSON_FOLLOW']
STORY_SIM_S = 60.0
WALL_PER_SIM = 1.0          # at speed 2 a sim second takes half; allow a loaded machine


class DemoTest(unittest.TestCase):

    def test_follow_bump_square_follow_with_nobody_typing(self):
        rospy.init_node('demo_test')
        simtest.wait_for_sim()
        start = rospy.get_time()
        states = simtest.Recorder('fsm/state', String)
        contact = simtest.Recorder('sim/contact', Int8MultiArray, queue_size=2000)

        def story_told():
            names = [m.data for _, m in states.snapshot()]
            return [n for k, n in enumerate(names) if k == 0 or n != names[k - 1]][:3] == STORY

        simtest.wait_until(lambda: story_told() or rospy.get_time() - start > STORY_SIM_S,
                           STORY_SIM_S * WALL_PER_SIM + simtest.DEFAULT_WAIT_WALL_S,
                           'the demo to tell its story')
        seen = [(round(t - start, 1), m.data) for t, m in states.snapshot()]
        self.assertTrue(story_told(), 'states in the first %g s: %r' % (STORY_SIM_S, seen))
        self.assertLessEqual(seen[-1][0], STORY_SIM_S, seen)
        square = [t for t, name in seen if name == 'DRIVE_SQUARE'][0]
        touches = [t - start for t, m in contact.snapshot() if any(m.data) and
                   t - start >= square]
        self.assertEqual(touches, [], 'the square touched something')


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'demo_test', DemoTest)
