#!/usr/bin/python3
"""WallFollow in the corridor world, judged by ground truth.

Acceptance (issue 3): at least 4 corners with no bump; on straights, after settling, the
distance within +-5 cm of ~distance_m and the heading within 5 degrees of the wall.

Corners and bumps are the scorer's figures (score/report). The distance and heading are
judged here, strictly, on every ground-truth sample of a straight: the sample's nearest
wall point lies at least STRAIGHT_CLEAR_M from both ends of its segment (away from
corners, which leaves about 5 s at 0.2 m/s to settle after each one), and the robot has
first settled (held the band for SETTLE_S after starting 0.8 m from the walls). The worst
sample must pass, not a median. The scorer's median-based wall figures are logged beside.
"""
import json
import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from std_msgs.msg import Int8MultiArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

from warmup_project.score_path import heading_error_to_line  # noqa: E402
from warmup_project.world import load_world  # noqa: E402

RUN_SIM_S = 160.0            # 5 corners or more on either side of the corridor at 0.2 m/s
MIN_CORNERS = 4
BAND_M = 0.05
HEADING_DEG = 5.0
STRAIGHT_CLEAR_M = 1.0
SETTLE_S = 3.0
RUN_WALL_TIMEOUT_S = 100.0


def nearest_segment(x, y, segments):
    """For each sample: distance to the nearest segment, its direction, and the distance
    of the nearest point from the segment's nearer end."""
    seg = np.asarray(segments, float).reshape(-1, 4)
    px, py = np.asarray(x)[:, None], np.asarray(y)[:, None]
    ax, ay = seg[:, 0][None], seg[:, 1][None]
    ex, ey = (seg[:, 2] - seg[:, 0])[None], (seg[:, 3] - seg[:, 1])[None]
    length = np.hypot(ex, ey)
    u = np.clip(((px - ax) * ex + (py - ay) * ey) / (length * length), 0.0, 1.0)
    d = np.hypot(ax + u * ex - px, ay + u * ey - py)
    j = np.argmin(d, axis=1)
    rows = np.arange(len(j))
    along = u[rows, j] * length[0, j]
    from_end = np.minimum(along, length[0, j] - along)
    return d[rows, j], np.arctan2(ey[0, j], ex[0, j]), from_end


def settled_from(t, in_band, settle_s):
    """Index of the first sample after the band has held for settle_s, or None."""
    start = None
    for i, ok in enumerate(in_band):
        if not ok:
            start = None
            continue
        if start is None:
            start = t[i]
        if t[i] - start >= settle_s:
            return i
    return None


class TestWallFollow(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('wall_follow_test')
        cls.distance_m = rospy.get_param('~distance_m', 0.5)
        cls.world = load_world(rospy.get_param('~world', 'corridor'))
        simtest.wait_for_sim()
        cls.truth = simtest.GroundTruth()
        cls.bumps = simtest.Recorder('bump', Int8MultiArray, queue_size=1000)
        start_wall = time.time()
        end_sim = rospy.get_time() + RUN_SIM_S
        simtest.wait_until(lambda: rospy.get_time() >= end_sim, RUN_WALL_TIMEOUT_S,
                           '%.0f s of sim time' % RUN_SIM_S)
        cls.wall_s = time.time() - start_wall
        cls.report = simtest.score_report()
        cls.figures = cls.judge()
        summary = dict(seed=rospy.get_param('~seed', None), wall_s=round(cls.wall_s, 1),
                       **cls.figures)
        summary.update({k: cls.report.get(k) for k in (
            'bumps', 'corners', 'wall_distance_m', 'wall_distance_p05_m', 'wall_distance_p95_m',
            'wall_within_band_fraction', 'wall_heading_error_deg', 'wall_samples')})
        line = 'wall_follow figures: %s' % json.dumps(summary, sort_keys=True)
        rospy.loginfo(line)
        print(line)

    @classmethod
    def judge(cls):
        path = np.array(cls.truth.path())
        out_dir = os.environ.get('ROS_HOME')
        if out_dir:      # the true path, for a look afterwards (tools: plot_run)
            np.savetxt(os.path.join(out_dir, 'wall_follow_path_seed%s.csv'
                                    % rospy.get_param('~seed', 'x')), path, delimiter=',',
                       header='t_s,x_m,y_m,yaw_rad', fmt='%.4f')
        t, x, y, yaw = path.T
        d, direction, from_end = nearest_segment(x, y, cls.world.segments)
        err = np.abs(d - cls.distance_m)
        first = settled_from(t, err <= BAND_M, SETTLE_S)
        judged = from_end >= STRAIGHT_CLEAR_M
        if first is None:
            judged[:] = False
        else:
            judged[:first] = False
        heading = np.degrees(heading_error_to_line(yaw, direction))
        out = dict(samples=int(judged.sum()), settled_at_s=None if first is None else
                   round(float(t[first] - t[0]), 1))
        if judged.any():
            out.update(max_distance_error_m=round(float(err[judged].max()), 4),
                       p95_distance_error_m=round(float(np.percentile(err[judged], 95)), 4),
                       max_heading_error_deg=round(float(heading[judged].max()), 2),
                       p95_heading_error_deg=round(float(np.percentile(heading[judged], 95)), 2))
        return out

    def test_corners_and_no_bump(self):
        pressed = [m for _, m in self.bumps.snapshot() if any(m.data)]
        self.assertEqual(len(pressed), 0, 'bump switches pressed in %d messages' % len(pressed))
        self.assertEqual(self.report['bumps'], 0)
        self.assertGreaterEqual(self.report['corners'], MIN_CORNERS, self.report)

    def test_distance_on_straights(self):
        f = self.figures
        self.assertIsNotNone(f['settled_at_s'], 'never settled within %.2f m' % BAND_M)
        self.assertGreater(f['samples'], 100, f)
        self.assertLessEqual(f['max_distance_error_m'], BAND_M, f)

    def test_heading_on_straights(self):
        f = self.figures
        self.assertGreater(f['samples'], 100, f)
        self.assertLessEqual(f['max_heading_error_deg'], HEADING_DEG, f)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'wall_follow_test', TestWallFollow)
