#!/usr/bin/python3
"""ObstacleAvoid (obstacle_avoid.launch, the node and its defaults) in one random obstacle field.

The field, its goal, the simulator and the scorer come from obstacle_fields.test. Here: once
the scorer listens, launch obstacle_avoid.launch (sim:=false) with the field's goal file, wait
for it to end by itself (the node ends at its goal), then judge by ground truth: the true final
position within 0.2 m of the goal (the figures of obstacle_avoid_test.Judge and the scorer's),
no switch pressed during the run.
"""
import json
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
from obstacle_avoid_test import GOAL_M, Judge  # noqa: E402

RUN_WALL_TIMEOUT_S = 40.0     # 3 to 4 m at 0.25 m/s (15 to 30 s of sim time) at ~8x, with slack
SETTLE_SIM_S = 0.5


class TestObstacleField(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('obstacle_fields_test')
        simtest.wait_for_sim()
        rospy.wait_for_service('score/report', timeout=simtest.DEFAULT_WAIT_WALL_S)
        cls.field = rospy.get_param('~field')
        goal = (rospy.get_param('~goal_x'), rospy.get_param('~goal_y'))
        cls.judge = Judge(rospy.get_param('~world'), goal)
        simtest.sleep_sim(SETTLE_SIM_S)      # the scorer and the judge have seen the start
        cls.log = tempfile.NamedTemporaryFile('w+', prefix='obstacle_fields_launch_',
                                              suffix='.log', delete=False)
        # the launch file by its full path (a package-relative look-up is ambiguous in the
        # catkin workspace, whose src/ links back to the checkout)
        launch = os.path.join(rospkg.RosPack().get_path('warmup_project'), 'launch',
                              'obstacle_avoid.launch')
        cmd = ['roslaunch', launch, 'sim:=false',
               'goal_file:=%s' % rospy.get_param('~goal_file'),
               'goal_tolerance_m:=%g' % rospy.get_param('~goal_tolerance_m')]
        start, wall0 = rospy.get_time(), time.time()
        proc = subprocess.Popen(cmd, stdout=cls.log, stderr=subprocess.STDOUT)
        try:
            cls.rc = proc.wait(timeout=RUN_WALL_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            proc.terminate()
            proc.wait(timeout=10.0)
            cls.rc = None
        simtest.sleep_sim(SETTLE_SIM_S)
        cls.ours = cls.judge.figures('ended' if cls.rc == 0 else 'rc %r' % cls.rc,
                                     rospy.get_time() - start)
        cls.scored = simtest.score_report()
        cls.judge.close()
        line = ('OBSTACLE_FIELD %s seed=%s wall=%.1fs ours=%s scorer=%s'
                % (cls.field, rospy.get_param('~seed', '?'), time.time() - wall0,
                   json.dumps(cls.ours), json.dumps(cls.scored)))
        rospy.loginfo(line)
        print(line)

    def launch_log(self):
        self.log.seek(0)
        return self.log.read()[-3000:]

    def test_ends_at_the_goal(self):
        self.assertEqual(self.rc, 0, 'obstacle_avoid.launch did not end by itself within %.0f s '
                         'wall: %s; its log:\n%s' % (RUN_WALL_TIMEOUT_S, self.ours,
                                                     self.launch_log()))
        self.assertLessEqual(self.ours['final_goal_distance_m'], GOAL_M, self.ours)
        self.assertLessEqual(self.scored['final_goal_distance_m'], GOAL_M, self.scored)

    def test_no_bump(self):
        self.assertEqual(self.scored['bumps'], 0, self.scored)
        self.assertEqual(self.scored['contact_s'], 0.0, self.scored)
        self.assertEqual(self.ours['bumps'], 0, self.ours)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'obstacle_fields', TestObstacleField)
