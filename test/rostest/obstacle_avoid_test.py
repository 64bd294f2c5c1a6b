#!/usr/bin/python3
"""ObstacleAvoid in the obstacles world (noise on), judged by ground truth; the original beside it.

The default method (the planner) runs first, built in-process the way the state machine builds one
(its own param namespace, overrides); the scorer's figures (score/report, task goal) are taken
when it ends. Acceptance (issue 3): it ends 'done', the true final position within 0.2 m of the
goal, no bump. Then the simulator is reset and the original's plain potential field
(method 'field2017') runs from the same start; its figures, computed here from
sim/ground_truth and bump, are printed beside ours and not asserted. Last, the planner
runs again and the bumper is pressed (sim/press_bump): it must back off.

`Judge` (figures from ground truth, the world's geometry) is shared with obstacle_fields_test.py.
"""
import json
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from std_msgs.msg import Int8MultiArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project import neato  # noqa: E402
from warmup_project.geometry import to_parent  # noqa: E402
from warmup_project.world import load_world  # noqa: E402

GOAL_M = 0.2                  # acceptance: the true final position this near the goal
RUN_LIMIT_SIM_S = 60.0        # a 3.5 m goal at 0.25 m/s with detours: well inside this
SETTLE_SIM_S = 0.5
DEFAULT_GOAL = (3.5, 0.0)     # worlds/obstacles.yaml
GOAL_TOLERANCE_M = 0.1        # the controller's default (odometry drifts up to ~0.1 m)
MOVING_MPS = 0.1              # bump reflex check: press the bumper once the robot drives at this
MOVING_WAIT_SIM_S = 10.0      # ...which it must within this of the start (at speed 8 the
                              # controller's own start-up can take a few sim s)
POLL_SIM_S = 0.1
REFLEX_WATCH_SIM_S = 1.5      # and watch the true speed this long after the press
BACKING_MPS = -0.05           # a true speed below this is backing off


class Judge(object):
    """Figures of one run from sim/ground_truth and bump, against the world's geometry."""

    def __init__(self, world, goal_rel):
        self.world = load_world(world)
        self.goal_world = to_parent(self.world.robot_start, goal_rel)
        self.truth = simtest.GroundTruth()
        self.bumps = simtest.Recorder('bump', Int8MultiArray, queue_size=2000)

    def clear(self):
        self.truth.clear()
        self.bumps.clear()

    def figures(self, outcome, sim_s):
        path = self.truth.path()
        pressed = [neato.any_pressed(neato.bump_from_msg(m)) for _, m in self.bumps.snapshot()]
        rising = sum(1 for a, b in zip([False] + pressed, pressed) if b and not a)
        clearance = min((self.world.distance_to_nearest(x, y) for _, x, y, _ in path),
                        default=math.inf) - neato.ROBOT_RADIUS_M
        x, y = (path[-1][1], path[-1][2]) if path else (math.nan, math.nan)
        return {
            'outcome': outcome,
            'time_s': round(sim_s, 2),
            'final_goal_distance_m': round(math.hypot(x - self.goal_world[0],
                                                      y - self.goal_world[1]), 4),
            'bumps': rising,
            'min_clearance_m': round(clearance, 4),
            'path_length_m': round(self.truth.path_length_m(), 3),
        }

    def close(self):
        self.truth.unregister()
        self.bumps.unregister()


def run_controller(method, goal_rel, limit_sim_s=RUN_LIMIT_SIM_S, **overrides):
    """Build an ObstacleAvoid in-process, run it to its outcome or the limit; (outcome, sim s)."""
    from warmup_project.controllers.obstacle_avoid import ObstacleAvoid
    params = dict(method=method, goal_x=goal_rel[0], goal_y=goal_rel[1],
                  goal_tolerance_m=GOAL_TOLERANCE_M, **overrides)
    ctl = ObstacleAvoid(param_ns='~%s/' % method, overrides=params)
    try:
        start = rospy.get_time()
        outcome = ctl.run(preempt=lambda: rospy.get_time() - start > limit_sim_s)
        return outcome, rospy.get_time() - start
    finally:
        ctl.close()


class TestObstacleAvoid(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('obstacle_avoid_test')
        simtest.wait_for_sim()
        cls.goal = (rospy.get_param('~goal_x', DEFAULT_GOAL[0]),
                    rospy.get_param('~goal_y', DEFAULT_GOAL[1]))
        cls.judge = Judge(rospy.get_param('~world', 'obstacles'), cls.goal)
        rospy.wait_for_service('score/report', timeout=simtest.DEFAULT_WAIT_WALL_S)
        simtest.sleep_sim(SETTLE_SIM_S)
        wall0 = time.time()
        outcome, sim_s = run_controller('planner', cls.goal)
        simtest.sleep_sim(SETTLE_SIM_S)
        cls.ours = cls.judge.figures(outcome, sim_s)
        cls.scored = simtest.score_report()
        cls.wall_s = time.time() - wall0
        # the original's plain field from the same start, for comparison only
        simtest.reset_sim()
        simtest.sleep_sim(SETTLE_SIM_S)
        cls.judge.clear()
        outcome, sim_s = run_controller('field2017', cls.goal)
        cls.baseline = cls.judge.figures(outcome, sim_s)
        cls.reflex_speeds = cls.bump_reflex()
        cls.judge.close()
        seed = rospy.get_param('~seed', '?')
        rospy.loginfo('obstacle_avoid (obstacles world, seed %s, %.1f s wall): planner %s; '
                      'scorer %s' % (seed, cls.wall_s, json.dumps(cls.ours),
                                     json.dumps(cls.scored)))
        rospy.loginfo('obstacle_avoid baseline (original plain field, seed %s): %s'
                      % (seed, json.dumps(cls.baseline)))
        print('OBSTACLE_AVOID seed=%s planner=%s field2017=%s scorer=%s'
              % (seed, json.dumps(cls.ours), json.dumps(cls.baseline), json.dumps(cls.scored)))

    @classmethod
    def bump_reflex(cls):
        """Run the planner, press the bumper; the true speeds after the press."""
        simtest.reset_sim()
        simtest.sleep_sim(SETTLE_SIM_S)
        runner = threading.Thread(target=run_controller, args=('planner', cls.goal),
                                  kwargs={'limit_sim_s': MOVING_WAIT_SIM_S + REFLEX_WATCH_SIM_S})
        runner.start()
        start = rospy.get_time()
        while cls.judge.truth.twist()[0] < MOVING_MPS and \
                rospy.get_time() < start + MOVING_WAIT_SIM_S:
            simtest.sleep_sim(POLL_SIM_S)
        cls.judge.clear()
        simtest.press_bump()
        simtest.sleep_sim(REFLEX_WATCH_SIM_S)
        runner.join()
        return [m.twist.twist.linear.x for _, m in cls.judge.truth.snapshot()]

    def test_bump_reflex_backs_off(self):
        self.assertTrue(self.reflex_speeds, 'no ground truth after the press')
        self.assertLess(min(self.reflex_speeds), BACKING_MPS,
                        'no backing off after a bump: true speeds %s' % self.reflex_speeds[:40])

    def test_reaches_the_goal_and_says_done(self):
        self.assertEqual(self.ours['outcome'], 'done', self.ours)
        self.assertLessEqual(self.ours['final_goal_distance_m'], GOAL_M, self.ours)

    def test_scorer_agrees(self):
        self.assertTrue(self.scored['goal_reached'], self.scored)
        self.assertLessEqual(self.scored['final_goal_distance_m'], GOAL_M, self.scored)

    def test_no_bump(self):
        self.assertEqual(self.ours['bumps'], 0, self.ours)
        self.assertEqual(self.scored['bumps'], 0, self.scored)
        self.assertGreater(self.ours['min_clearance_m'], 0.0, self.ours)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'obstacle_avoid', TestObstacleAvoid)
