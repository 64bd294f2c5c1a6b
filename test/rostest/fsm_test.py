#!/usr/bin/python3
"""The state machine against the simulator, judged by ground truth.

fsm.test: the person walks, the robot follows; a tap on the bumper (sim/press_bump)
starts DRIVE_SQUARE; a second tap during the square changes nothing; the square closes
within 5 cm with 90 +- 3 degree corners; then PERSON_FOLLOW again, and the robot follows:
it finds the person again and closes in (how long that takes depends on where the square
left the robot: 8 to 36 s in runs of this world), settles (3 s in the band), then keeps it
(0.8 +- 0.3 m there: see AGAIN_BAND_M).
"""
import math
import os
import sys
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project.score import ScoreConfig, Scorer  # noqa: E402

FOLLOW_M = 0.8
BAND_M = 0.2
# After the square the person, who walks a loop and stops 8 s at each corner, may come toward
# and past the robot (which backs off at 0.1 m/s at most): following again is judged in the
# fault matrix's band for the state machine, 0.8 +- 0.3 m
AGAIN_BAND_M = 0.3
SIDE_M = 1.0
SETTLE_SIM_S = 25.0         # sim time for the follower to lock on and close in
REFIND_SIM_S = 60.0         # after the square: sim time to find the person again and close in
HELD_SIM_S = 3.0            # ...and be settled: this long in the band without a break
POLL_SIM_S = 0.5            # how often the test looks at the ground truth while waiting
FOLLOW_CHECK_SIM_S = 20.0   # sim time over which following is judged
MIN_IN_BAND = 0.8           # share of samples within the band while following
SQUARE_WALL_S = 120.0       # wall time allowed for one square at the test's speed factor
CLOSURE_M = 0.05
CORNER_TOL_DEG = 3.0
REST_MPS = 0.005            # speeds this near the slowest count as the same rest
TURN_WEIGHT_M = 0.2         # slowness = |v| + this * |w| (a turn at 1 rad/s counts as 0.2 m/s)
SEEN_LATE_S = 1.0           # a transition is looked for within this of when it was seen


class StateWatcher(simtest.Recorder):
    def __init__(self):
        super(StateWatcher, self).__init__('fsm/state', String)

    def state(self):
        msg = self.latest()
        return msg.data if msg else None

    def wait_state(self, name, timeout_wall_s):
        simtest.wait_until(lambda: self.state() == name, timeout_wall_s, 'fsm state ' + name)

    def states_since(self, t_s):
        return [m.data for t, m in self.snapshot() if t >= t_s]


def person_distances(truth, person, since_s):
    """Distances robot-person (ground truth) at the person's samples after since_s."""
    poses = [(t, x, y) for t, x, y, _ in truth.path() if t >= since_s]
    out = []
    j = 0
    for t, msg in person.snapshot():
        if t < since_s or not poses:
            continue
        while j + 1 < len(poses) and poses[j + 1][0] <= t:
            j += 1
        out.append(math.hypot(msg.pose.position.x - poses[j][1],
                              msg.pose.position.y - poses[j][2]))
    return out


def wait_in_band(truth, person, since_s, timeout_sim_s, band_m):
    """The sim time at which the robot has been within the band of the person (ground truth)
    for HELD_SIM_S without a break, after since_s; None if not within timeout_sim_s. (The
    first moment in the band can be the approach passing through it.)"""
    held_from = None
    while rospy.get_time() < since_s + timeout_sim_s:
        simtest.sleep_sim(POLL_SIM_S)
        now = rospy.get_time()
        distances = person_distances(truth, person, now - POLL_SIM_S)
        if distances and all(abs(d - FOLLOW_M) <= band_m for d in distances):
            held_from = now - POLL_SIM_S if held_from is None else held_from
            if now - held_from >= HELD_SIM_S:
                return now
        else:
            held_from = None
    return None


def in_band_share(distances, band_m=BAND_M):
    inside = sum(1 for d in distances if abs(d - FOLLOW_M) <= band_m)
    return inside / float(len(distances)) if distances else 0.0


def rest_runs(samples):
    """The runs of consecutive samples [(t, v, w)] at the slowest the robot gets among them
    (within REST_MPS): [[t, ...], ...]."""
    def slowness(sample):
        return abs(sample[1]) + TURN_WEIGHT_M * abs(sample[2])
    least = min(slowness(x) for x in samples)
    runs, last = [], False
    for x in samples:
        still = slowness(x) <= least + REST_MPS
        if still and not last:
            runs.append([])
        if still:
            runs[-1].append(x[0])
        last = still
    return runs


def nearest_run(runs, t):
    return min(runs, key=lambda run: 0.0 if run[0] <= t <= run[-1] else
               min(abs(run[0] - t), abs(run[-1] - t)))


def square_span(samples, t_bump, t_square, t_done):
    """(start, end) stamps of the square in the ground truth [(t, v, w)]. The machine stops
    the robot at each transition: the square starts where the rest nearest to when it was
    seen to start ends, and ends where the rest nearest to when it was seen to end begins.
    The states are latched and unstamped, so when the test sees them says only roughly when
    the transitions were: by then the robot may have moved on (0.2 sim s for a 100 ms wall
    lag at speed 2)."""
    before = [x for x in samples if t_bump <= x[0] <= t_square + SEEN_LATE_S]
    after = [x for x in samples if t_done - SEEN_LATE_S <= x[0] <= t_done + SEEN_LATE_S]
    if not before or not after:
        return None
    return nearest_run(rest_runs(before), t_square)[-1], nearest_run(rest_runs(after), t_done)[0]


def square_figures(truth, t_bump, t_square, t_done):
    msgs = [(m.header.stamp.to_sec(), m) for _, m in truth.snapshot()]
    span = square_span([(t, m.twist.twist.linear.x, m.twist.twist.angular.z) for t, m in msgs],
                       t_bump, t_square, t_done)
    s = Scorer(ScoreConfig(task='square', side_m=SIDE_M))
    for t, m in msgs:
        if span is not None and span[0] <= t <= span[1]:
            x, y, yaw = simtest.pose_of(m)
            s.add_pose(t, x, y, yaw, m.twist.twist.linear.x, m.twist.twist.angular.z)
    return s.figures()


class FsmTest(unittest.TestCase):
    def test_follow_bump_square_follow(self):
        simtest.wait_for_sim()
        states = StateWatcher()
        truth = simtest.GroundTruth()
        person = simtest.Recorder('sim/person', PoseStamped, queue_size=1000)
        states.wait_state('PERSON_FOLLOW', 60)

        # 1. it follows the person
        simtest.sleep_sim(SETTLE_SIM_S)
        t_follow = rospy.get_time()
        simtest.sleep_sim(FOLLOW_CHECK_SIM_S)
        share = in_band_share(person_distances(truth, person, t_follow))
        rospy.loginfo('fsm_test: before the bump %.0f %% of the time within %.1f +- %.1f m'
                      % (100 * share, FOLLOW_M, BAND_M))
        self.assertGreaterEqual(share, MIN_IN_BAND)

        # 2. a tap on the bumper: a square from where it is
        t_bump = rospy.get_time()
        self.assertTrue(simtest.press_bump().success)
        states.wait_state('DRIVE_SQUARE', 30)
        t_square = rospy.get_time()

        # 3. a second tap halfway changes nothing
        simtest.sleep_sim(4.0)
        self.assertEqual(states.state(), 'DRIVE_SQUARE')
        simtest.press_bump()
        states.wait_state('PERSON_FOLLOW', SQUARE_WALL_S)
        t_done = rospy.get_time()
        self.assertEqual(states.states_since(t_bump), ['DRIVE_SQUARE', 'PERSON_FOLLOW'],
                         'the second bump must not restart or end the square')

        fig = square_figures(truth, t_bump, t_square, t_done)
        rospy.loginfo('fsm_test: square closure %.3f m, corners %s deg, sides %s m'
                      % (fig['closure_error_m'], fig['corners_deg'], fig['sides_m']))
        self.assertLessEqual(fig['closure_error_m'], CLOSURE_M)
        self.assertEqual(len(fig['sides_m']), 4, fig)
        for side in fig['sides_m']:
            self.assertAlmostEqual(side, SIDE_M, delta=CLOSURE_M)
        # the corners between the sides (the square may be planned turned, ~fit_square: its
        # first turn comes before its first side, and its last brings it back to the start's
        # heading, half round or not at all)
        self.assertGreaterEqual(len(fig['corners_deg']), 3, fig)
        for corner in fig['corners_deg'][:3]:
            self.assertAlmostEqual(corner, 90.0, delta=CORNER_TOL_DEG)

        # 4. and follows again: finds the person, closes in, keeps the band
        t_again = wait_in_band(truth, person, t_done, REFIND_SIM_S, AGAIN_BAND_M)
        self.assertIsNotNone(t_again, 'not back within %.1f +- %.1f m of the person for %.0f s '
                             'within %.0f s of the square' % (
                                 FOLLOW_M, AGAIN_BAND_M, HELD_SIM_S, REFIND_SIM_S))
        rospy.loginfo('fsm_test: back in the band %.1f s after the square' % (t_again - t_done))
        simtest.sleep_sim(FOLLOW_CHECK_SIM_S)
        share = in_band_share(person_distances(truth, person, t_again), AGAIN_BAND_M)
        rospy.loginfo('fsm_test: after the square %.0f %% of the time within %.1f +- %.1f m'
                      % (100 * share, FOLLOW_M, AGAIN_BAND_M))
        self.assertGreaterEqual(share, MIN_IN_BAND)


if __name__ == '__main__':
    rospy.init_node('fsm_test')
    rostest.rosrun('warmup_project', 'fsm_test', FsmTest)
