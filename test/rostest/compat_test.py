#!/usr/bin/python3
"""Compatibility of the interface: a controller written the way course students write them
(test/compat/), run unchanged against neato_sim in the profile the .test file names, judged by
the simulator's ground truth (sim/ground_truth, sim/person, both in world).

~controller: wall (wall_follower_2beam.py, world corridor, started by the .test file),
             person (nearest_person_follower.py, world person, started by the .test file),
             square (odom_square.py, world empty, started here so that its exit code is seen).
~profile:    neato or gazebo, for the messages only; ~duration_s: sim seconds to watch.

Every controller must connect (publish cmd_vel that the simulator hears) and move the robot
(>= MOVED_M of true path). Where its law is sound it must also do its job:
- square: ends by itself with 0, the true path passes within CORNER_M of each of the four
  corners of the 1 m square from the start pose, and closes within CLOSURE_M;
- wall: on the corridor's straights (away from corners) the true distance to the outer wall,
  which is on its right, is 0.5 +- WALL_TOL_M for at least WALL_FRACTION of the samples;
- person: the true distance to the person is 0.8 +- PERSON_TOL_M at least half the time.
  In the neato profile a miss is a known failure (counted skipped, with its reason): the
  nearest-point law can be captured by a wall when the legs' sparse returns thin out; in
  gazebo every leg beam returns and the miss is a failure.
Per profile, what differs for these students: a missing beam is 0.0 (neato) or inf (gazebo),
both skipped by the careful student; the neato profile misses about 70 % of the beams, so
the wall follower's two fixed beams are often empty and it holds its last readings for 1 s,
then drives straight; the neato profile caps wheel speeds at 0.3 m/s, gazebo does not.
"""
import math
import os
import subprocess
import sys
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from geometry_msgs.msg import PoseStamped, Twist

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

MOVED_M = 0.3
# square
SIDE_M = 1.0
CORNER_M = 0.10
CLOSURE_M = 0.10
SQUARE_WALL_TIMEOUT_S = 90.0      # wall seconds for the whole square (about 8 s at speed 4)
# wall follower
WALL_TARGET_M, WALL_TOL_M = 0.5, 0.15
WALL_SETTLE_S = 10.0              # sim seconds to get from 0.8 m to 0.5 m
STRAIGHT_CLEAR_M = 1.2            # a sample this near a wall's vertex is not on a straight
WALL_FRACTION = 0.9
MIN_STRAIGHT_S = 15.0             # the run must spend this long on straights to be judged
# person follower
PERSON_TARGET_M, PERSON_TOL_M = 0.8, 0.5
PERSON_FRACTION = 0.5
PERSON_SETTLE_S = 5.0


def seg_dist(p, a, b):
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def world_walls(name):
    path = os.path.join(rospkg.RosPack().get_path('warmup_project'), 'worlds', name + '.yaml')
    with open(path) as f:
        return yaml.safe_load(f)['walls']


class TestCompat(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('compat_test')
        cls.controller = rospy.get_param('~controller')
        cls.profile = rospy.get_param('~profile', 'neato')
        cls.duration_s = float(rospy.get_param('~duration_s', 60.0))
        simtest.wait_for_sim()
        cls.truth = simtest.GroundTruth()
        cls.person = simtest.Recorder('sim/person', PoseStamped, queue_size=1000)
        cls.cmds = simtest.Recorder('cmd_vel', Twist, queue_size=1000)
        cls.truth.wait_for(1)
        cls.start = cls.truth.pose(fresh=True)
        cls.rc, cls.log = None, ''
        if cls.controller == 'square':
            script = os.path.join(rospkg.RosPack().get_path('warmup_project'), 'test', 'compat',
                                  'odom_square.py')
            proc = subprocess.Popen([script], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
            try:
                cls.log = proc.communicate(timeout=SQUARE_WALL_TIMEOUT_S)[0].decode(errors='replace')
                cls.rc = proc.returncode
            except subprocess.TimeoutExpired:
                proc.terminate()
                cls.log = proc.communicate(timeout=10.0)[0].decode(errors='replace')
            simtest.sleep_sim(1.0)
        else:
            simtest.sleep_sim(cls.duration_s)
        cls.path = cls.truth.path()
        cls.truth.unregister()
        cls.person.unregister()
        cls.cmds.unregister()

    def test_connected(self):
        """The controller published commands on cmd_vel and the simulator subscribes to it."""
        self.assertGreater(self.cmds.count(), 5, 'no cmd_vel from the %s controller (%s profile)'
                           % (self.controller, self.profile))

    def test_moved(self):
        moved = self.truth.path_length_m()
        print('[%s/%s] true path %.2f m' % (self.controller, self.profile, moved))
        self.assertGreater(moved, MOVED_M)

    def test_job(self):
        getattr(self, 'judge_' + self.controller)()

    def judge_square(self):
        x0, y0, th0 = self.start
        print(self.log[-2000:])
        self.assertEqual(self.rc, 0, 'odom_square.py did not end with 0 within %.0f s: rc %s'
                         % (SQUARE_WALL_TIMEOUT_S, self.rc))
        misses = []
        for fx, fy in [(1, 0), (1, 1), (0, 1)]:
            cx = x0 + SIDE_M * (fx * math.cos(th0) - fy * math.sin(th0))
            cy = y0 + SIDE_M * (fx * math.sin(th0) + fy * math.cos(th0))
            misses.append(min(math.hypot(p[1] - cx, p[2] - cy) for p in self.path))
        closure = math.hypot(self.path[-1][1] - x0, self.path[-1][2] - y0)
        print('[square/%s] corner misses %s m, closure %.3f m'
              % (self.profile, ['%.3f' % m for m in misses], closure))
        for k, m in enumerate(misses):
            self.assertLess(m, CORNER_M, 'corner %d missed by %.3f m' % (k + 1, m))
        self.assertLess(closure, CLOSURE_M)

    def judge_wall(self):
        walls = world_walls('corridor')
        outer = list(zip(walls[0], walls[0][1:]))
        vertices = [tuple(v) for w in walls for v in w]
        t0 = self.path[0][0]
        errs, dt = [], []
        for (t, x, y, _), nxt in zip(self.path, self.path[1:]):
            if t - t0 < WALL_SETTLE_S:
                continue
            if min(math.hypot(x - vx, y - vy) for vx, vy in vertices) < STRAIGHT_CLEAR_M:
                continue
            errs.append(min(seg_dist((x, y), a, b) for a, b in outer) - WALL_TARGET_M)
            dt.append(nxt[0] - t)
        straight_s = sum(dt)
        inside = sum(d for e, d in zip(errs, dt) if abs(e) <= WALL_TOL_M)
        frac = inside / straight_s if straight_s > 0 else 0.0
        print('[wall/%s] %.1f s on straights, %.0f %% within %.2f m of %.1f m; error min %.3f '
              'max %.3f m' % (self.profile, straight_s, 100 * frac, WALL_TOL_M, WALL_TARGET_M,
                              min(errs) if errs else float('nan'),
                              max(errs) if errs else float('nan')))
        self.assertGreater(straight_s, MIN_STRAIGHT_S, 'the robot hardly drove on the straights')
        self.assertGreaterEqual(frac, WALL_FRACTION)

    def judge_person(self):
        people = [(m.header.stamp.to_sec(), m.pose.position.x, m.pose.position.y)
                  for _, m in self.person.snapshot()]
        self.assertTrue(people, 'no sim/person')
        t0 = self.path[0][0]
        n, good, dists, j = 0, 0, [], 0
        for t, x, y, _ in self.path:
            if t - t0 < PERSON_SETTLE_S:
                continue
            while j + 1 < len(people) and people[j + 1][0] <= t:
                j += 1
            d = math.hypot(people[j][1] - x, people[j][2] - y)
            dists.append(d)
            n += 1
            good += abs(d - PERSON_TARGET_M) <= PERSON_TOL_M
        frac = good / n if n else 0.0
        dists.sort()
        print('[person/%s] %.0f %% of %d samples within %.1f m of %.1f m; distance median %.2f, '
              'max %.2f m' % (self.profile, 100 * frac, n, PERSON_TOL_M, PERSON_TARGET_M,
                              dists[len(dists) // 2] if dists else float('nan'),
                              dists[-1] if dists else float('nan')))
        if frac < PERSON_FRACTION and self.profile == 'neato':
            # the nearest-point law has no notion of a person: whatever return is nearest in
            # the window wins. With the Neato's sparse returns (about half of a leg's beams, a
            # fresh draw every scan) the person's legs thin out as they turn the loop's corner,
            # 1.2 m from the walls, and the follower can lock on the wall at 0.8 m and stay
            # there. Gazebo returns every leg beam, so there the person stays the nearest point.
            simtest.known_failure(self, 'person follower %.0f %% < %.0f %%'
                                  % (100 * frac, 100 * PERSON_FRACTION),
                                  'issue 12: a nearest-point law is captured by a wall nearer '
                                  'than the person on the neato profile\'s sparse returns')
        self.assertGreaterEqual(frac, PERSON_FRACTION)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'compat_test', TestCompat)
