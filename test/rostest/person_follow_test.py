#!/usr/bin/python3
"""PersonFollow against neato_sim's person world, judged by ground truth.

The .test file starts the simulator and the person_follow node (launch/person_follow.launch,
method tracker). The cases run in order:

  1. tracker: 60 s of sim time of the launched node following the walking person. After the
     first lock (the node's first person marker), the true distance (sim/person vs
     sim/ground_truth) is within +-BAND_M of follow_m at least MIN_IN_BAND of the time; no
     bump; the estimate (its marker, taken to world with the true pose) is within
     MAX_ESTIMATE_ERROR_M of the true person whenever the person is seen in the scan (green
     marker): no lock on a wall. While the track coasts through missing beams (yellow
     marker) its prediction is a guess, and a person turning a corner then walks away from
     it: that error is printed (estimate_coast_error_max_m), not asserted.
  2. bump ends the node: sim/press_bump; the node's run() returns 'bumped', the node exits
     and the robot stands still although the person walks on.
  3. baseline: sim/reset, then the original's method (PersonFollow with method 'baseline',
     built in this process as the state machine builds it) for 60 s; its figures are
     printed beside ours, not asserted.
  4. reset and follow again: the tracker built in this process; a bump ends run() with
     'bumped'; after reset() a new run() locks on and follows again.

The figures are computed here from sim/ground_truth and sim/person (not by the scorer node),
and printed as one JSON line per method: `PERSON_FIGURES {...}`.
"""
import json
import math
import os
import sys
import threading
import time
import unittest

import rosnode
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import Int8MultiArray
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project.controllers.base import BUMPED  # noqa: E402
from warmup_project.controllers.person_follow import NS_PERSON, PersonFollow  # noqa: E402
from warmup_project.geometry import to_parent  # noqa: E402
from warmup_project.markers import COLORS  # noqa: E402

PKG = 'warmup_project'
RUN_S = 60.0                  # sim seconds of following per method
FOLLOW_M = 0.8
BAND_M = 0.2
MIN_IN_BAND = 0.90
MAX_ESTIMATE_ERROR_M = 0.4
COLOR_TOL = 0.01              # marker colours arrive as float32
# the estimate is judged from this long after the lock: the first estimates of a new track,
# and their alignment with the ground-truth samples on a loaded machine, are still settling
ESTIMATE_SETTLE_S = 1.0
STILL_AFTER_BUMP_S = 3.0      # sim s the robot must stand still after the bump
STILL_M = 0.05
NODE = '/person_follow'
MARKERS = 'person_follow/markers'
AGAIN_FIRST_S = 10.0          # case 4: follow this long, bump, reset, follow this long again
AGAIN_SECOND_S = 15.0
LOOP_HZ = 10.0                # the follower's loop rate (its markers come at this rate)
RELEASE_S = 1.0               # sim s for the bump switches to open after a press
WALL_TIMEOUT_S = 60.0


def latest_before(samples, t):
    """The last (t, ...) sample with time <= t (samples sorted), or None."""
    lo, hi = 0, len(samples)
    while lo < hi:
        mid = (lo + hi) // 2
        if samples[mid][0] <= t:
            lo = mid + 1
        else:
            hi = mid
    return samples[lo - 1] if lo > 0 else None


def follow_figures(truth, people, estimates, bumps, t0, t1, follow_m=FOLLOW_M, band_m=BAND_M):
    """Figures of one run in [t0, t1] (sim s).

    truth: [(t, x, y, yaw)] true robot poses (world); people: [(t, x, y)] the true person;
    estimates: [(t, x, y, seen)] the follower's estimates in base_link at time t (seen: the
    person was matched in the scan, not coasting); bumps: [(t, pressed)].
    """
    truth = sorted(s for s in truth if t0 <= s[0] <= t1)
    people = sorted(people)
    est = sorted(e for e in estimates if t0 <= e[0] <= t1)
    out = {'run_s': round(t1 - t0, 2), 'lock_s': None, 'in_band_fraction': 0.0,
           'median_distance_m': None, 'min_distance_m': None,
           'estimate_error_max_m': None, 'estimate_error_median_m': None,
           'estimate_coast_error_max_m': None,
           'estimate_fraction': 0.0,
           'bumps': sum(1 for t, pressed in bumps if pressed and t0 <= t <= t1)}
    if not est or not truth:
        return out
    t_lock = est[0][0]
    out['lock_s'] = round(t_lock - t0, 2)
    dist = []
    for t, x, y, _ in truth:
        if t < t_lock:
            continue
        p = latest_before(people, t)
        if p is not None:
            dist.append(math.hypot(p[1] - x, p[2] - y))
    if dist:
        inside = [abs(d - follow_m) <= band_m for d in dist]
        out['in_band_fraction'] = round(sum(inside) / float(len(inside)), 4)
        out['median_distance_m'] = round(sorted(dist)[len(dist) // 2], 3)
        out['min_distance_m'] = round(min(dist), 3)
    errors, coast_errors = [], []
    for t, ex, ey, seen in est:
        if t < t_lock + ESTIMATE_SETTLE_S:
            continue
        pose, p = latest_before(truth, t), latest_before(people, t)
        if pose is None or p is None:
            continue
        wx, wy = to_parent(pose[1:], (ex, ey))
        error = math.hypot(wx - p[1], wy - p[2])
        if seen:
            errors.append((error, t))
        else:
            coast_errors.append(error)
    if coast_errors:
        out['estimate_coast_error_max_m'] = round(max(coast_errors), 3)
    if errors:
        worst = max(errors)
        values = sorted(e for e, _ in errors)
        out['estimate_error_max_m'] = round(worst[0], 3)
        out['estimate_error_worst_at_s'] = round(worst[1] - t0, 2)
        out['estimate_error_median_m'] = round(values[len(values) // 2], 3)
        out['estimate_off_fraction'] = round(
            sum(1 for e in values if e > MAX_ESTIMATE_ERROR_M) / float(len(values)), 4)
    # how much of the time after the lock an estimate existed (markers come at the loop rate)
    n_after = sum(1 for s in truth if s[0] >= t_lock)
    loop_marks = [e for e in estimates if t_lock <= e[0] <= t1]
    expected = max(1.0, (t1 - t_lock) * LOOP_HZ)
    out['estimate_fraction'] = round(min(1.0, len(loop_marks) / expected), 3) if n_after else 0.0
    return out


class Run(object):
    """Records what a run needs from now on: truth, person, the follower's markers, bumps."""

    def __init__(self):
        self.truth = simtest.GroundTruth()
        self.person = simtest.Recorder('sim/person', PoseStamped, queue_size=1000)
        self.markers = simtest.Recorder(MARKERS, MarkerArray, queue_size=1000)
        self.bump = simtest.Recorder('bump', Int8MultiArray, queue_size=1000)

    def clear(self):
        for r in (self.truth, self.person, self.markers, self.bump):
            r.clear()

    def figures(self, t0, t1):
        truth = [(m.header.stamp.to_sec(),) + simtest.pose_of(m) for _, m in self.truth.snapshot()]
        people = [(m.header.stamp.to_sec(), m.pose.position.x, m.pose.position.y)
                  for _, m in self.person.snapshot()]
        est = []
        for t, arr in self.markers.snapshot():
            for m in arr.markers:
                if m.ns == NS_PERSON and m.action == Marker.ADD:
                    # green: matched in this scan; yellow: coasting (see PersonFollow.draw)
                    seen = abs(m.color.r - COLORS['green'][0]) < COLOR_TOL
                    est.append((t, m.pose.position.x, m.pose.position.y, seen))
        bumps = [(t, any(m.data)) for t, m in self.bump.snapshot()]
        return follow_figures(truth, people, est, bumps, t0, t1)


def run_in_thread(controller):
    """controller.run() in a thread; returns (thread, result dict with 'outcome')."""
    result = {}

    def target():
        result['outcome'] = controller.run()
    th = threading.Thread(target=target)
    th.daemon = True
    th.start()
    return th, result


def print_figures(method, fig):
    line = 'PERSON_FIGURES ' + json.dumps(dict(fig, method=method, seed=rospy.get_param(
        '~seed', None)), sort_keys=True)
    print(line)
    rospy.loginfo(line)
    sys.stdout.flush()


class TestPersonFollow(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('person_follow_test')
        simtest.wait_for_sim()
        cls.run_rec = Run()

    def test_1_tracker_follows(self):
        rec = self.run_rec
        # the simulator ran while the nodes started: once the follower runs (its markers
        # come), put the robot and the person back at the world's start
        rec.markers.wait_for(1, WALL_TIMEOUT_S)
        simtest.reset_sim()
        t0 = rospy.get_time()
        rec.clear()
        simtest.sleep_sim(RUN_S)
        fig = rec.figures(t0, rospy.get_time())
        print_figures('tracker', fig)
        self.assertIsNotNone(fig['lock_s'], 'the follower never locked on the person: %s' % fig)
        self.assertEqual(fig['bumps'], 0, 'bumped while following: %s' % fig)
        self.assertLessEqual(fig['estimate_error_max_m'], MAX_ESTIMATE_ERROR_M,
                             'the estimate left the person (a wall?): %s' % fig)
        self.assertGreaterEqual(fig['in_band_fraction'], MIN_IN_BAND,
                                'distance within %.1f +- %.1f m too little of the time: %s'
                                % (FOLLOW_M, BAND_M, fig))

    def test_2_bump_ends_the_node(self):
        simtest.press_bump()
        simtest.wait_until(lambda: not rosnode.rosnode_ping(NODE, max_count=1),
                           WALL_TIMEOUT_S, 'the person_follow node to end after a bump')
        x0, y0, _ = self.run_rec.truth.pose()
        simtest.sleep_sim(STILL_AFTER_BUMP_S)
        x1, y1, _ = self.run_rec.truth.pose()
        self.assertLess(math.hypot(x1 - x0, y1 - y0), STILL_M,
                        'the robot moved after the bump ended the follower')

    def test_3_baseline_measured(self):
        simtest.reset_sim()
        rec = self.run_rec
        follower = PersonFollow(param_ns='~baseline/', overrides={'method': 'baseline',
                                                                  'follow_m': FOLLOW_M})
        t0 = rospy.get_time()
        rec.clear()
        end = t0 + RUN_S
        th, result = None, None
        follower_preempt = (lambda: rospy.get_time() >= end)
        result = {}

        def target():
            result['outcome'] = follower.run(preempt=follower_preempt)
        th = threading.Thread(target=target)
        th.daemon = True
        th.start()
        th.join(WALL_TIMEOUT_S)
        fig = rec.figures(t0, rospy.get_time())
        follower.close()
        print_figures('baseline', fig)
        self.assertFalse(th.is_alive(), 'the baseline follower did not stop')

    def test_4_reset_and_follow_again(self):
        simtest.reset_sim()
        rec = self.run_rec
        follower = PersonFollow(param_ns='~again/', overrides={'follow_m': FOLLOW_M})
        rec.clear()
        th, result = run_in_thread(follower)
        simtest.sleep_sim(AGAIN_FIRST_S)
        simtest.press_bump()
        th.join(WALL_TIMEOUT_S)
        self.assertFalse(th.is_alive(), 'run() did not return after a bump')
        self.assertEqual(result.get('outcome'), BUMPED)
        simtest.sleep_sim(RELEASE_S)     # the switches open again (a press lasts 0.2 s)
        follower.reset()
        t0 = rospy.get_time()
        rec.clear()
        end = t0 + AGAIN_SECOND_S
        result2 = {}

        def target():
            result2['outcome'] = follower.run(preempt=lambda: rospy.get_time() >= end)
        th2 = threading.Thread(target=target)
        th2.daemon = True
        th2.start()
        th2.join(WALL_TIMEOUT_S)
        fig = rec.figures(t0, rospy.get_time())
        follower.close()
        print_figures('again', fig)
        self.assertFalse(th2.is_alive(), 'the second run did not stop')
        self.assertIsNotNone(fig['lock_s'], 'no lock after reset(): %s' % fig)
        self.assertLess(abs(fig['median_distance_m'] - FOLLOW_M), BAND_M,
                        'not following after reset(): %s' % fig)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'person_follow', TestPersonFollow, sys.argv)
