#!/usr/bin/python3
"""Replay a real Neato recording into the running nodes and check where their commands point.

The .test file starts the nodes under test from their launch files (sim:=false, so they
listen to the recording as to a real robot) with /use_sim_time true. This test node waits
until they subscribe to scan, odom and bump, then runs

    rosbag play --clock -r ~rate BAG --topics /scan /odom /bump /tf /cmd_vel \
        /cmd_vel:=/recorded/cmd_vel /bump:=/bump_2017

so the recording's own commands go to /recorded/cmd_vel and the nodes' commands are the only
ones on their cmd_vel; the recording's neato_node/Bump goes to bump_relay (started by the
.test file), which gives the nodes the Noetic driver's type on /bump. It records every command (stamped with the bag's clock), and reads the
same recording with the rosbag API to say where the wall or the person was at each scan,
with the project's own perception (perception.wall.WallFinder, bag_report's PersonTracker
run): the same code the nodes run, but here offline and independent of the nodes' state.

The recordings are found at $WARMUP_BAGS, else at <repo root>/../shared/bags, the repo root
being two folders above this file's real path (the workspace's package is a folder of links,
so $(find warmup_project)/.. is not the repo's parent); the test is skipped when the bag is
absent.

Params (~):
  bag        the recording's file name in the bags folder
  mode       'wall' or 'person' or 'person_bump'
  rate       rosbag play's rate factor (default 2)
  wall:      side ('left'/'right'), nodes: 'ns:distance_m,ns:distance_m' (each node under
             namespace ns follows at distance_m; its commands on /ns/cmd_vel)
  person:    follow_m (the node's), node (its name, default /person_follow)

Checks, by mode:
  wall         for each node, over its commands at which the latest scan shows the side's
               wall nearly parallel (|angle| < PARALLEL_RAD), the way ahead clear, and the
               distance off the node's distance_m by more than DIST_MARGIN_M: the turn is
               toward the wall when it is too far and away from it when too near in at
               least MIN_AGREE of them (at least MIN_SAMPLES of them).
  person       over the commands while the node follows (non-zero) and the offline track
               has the person: sign(angular.z) = sign(bearing) where |bearing| >
               BEARING_MIN_RAD in MIN_AGREE of them; linear.x > 0 where the person is
               farther than follow_m + FAR_MARGIN_M in MIN_AGREE of them; the node follows
               in at least MIN_FOLLOWING of the commands where the track has the person.
  person_bump  the node is stopped at the recording's first bump: a zero Twist within
               BUMP_REACTION_S of it, no non-zero command after that, and the node has
               ended (run() returned 'bumped'); its steering before the bump is printed.
Every mode: the recording's commands arrived on /recorded/cmd_vel (the remap held) and every
command of the nodes is finite and within the robot's limits. The figures are printed as
one JSON line `REPLAY_FIGURES {...}`.
"""
import bisect
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
import unittest

import rosgraph
import rosnode
import rospy
import rostest
from geometry_msgs.msg import Twist

from warmup_project import neato
from warmup_project.geometry import all_finite, yaw_from_quaternion
from warmup_project.perception import wall as wallp
from warmup_project.tools.bag_report import analyse_bag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402  (beside this file)

PKG = 'warmup_project'
HERE = os.path.dirname(os.path.realpath(__file__))
REPO_ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_BAGS = os.path.join(REPO_ROOT, '..', 'shared', 'bags')
PLAY_TOPICS = ('/scan', '/odom', '/bump', '/tf', '/cmd_vel')
RECORDED_CMD = '/recorded/cmd_vel'
BUMP_2017_TOPIC = '/bump_2017'    # bump_relay's input: a recording's neato_node/Bump goes there
DEFAULT_RATE = 2.0
NODE_WAIT_S = 30.0            # wall s for the nodes to subscribe
PLAY_MARGIN_S = 20.0          # wall s allowed for rosbag play beyond the bag's length / rate
SETTLE_S = 1.0                # wall s after the play for the last commands to arrive
MAX_SCAN_AGE_S = 0.6          # a command is judged against a scan at most this old (bag s)
MIN_SAMPLES = 15
MIN_AGREE = 0.8
MIN_FOLLOWING = 0.5
TURN_EPS_RADPS = 1e-3         # a turn rate below this is no turn
MOVE_EPS = 1e-6               # a command with both parts below this is a stop
LIMIT_EPS = 1e-6
# wall
PARALLEL_RAD = 0.12           # kp_angle * this stays well below kp_dist * DIST_MARGIN_M
DIST_MARGIN_M = 0.15
CLEAR_AHEAD_M = 0.85          # look_ahead_m + clear_margin_m of the wall follower's defaults
STRIP_MARGIN_M = 0.05
# person
BEARING_MIN_RAD = 0.15
FAR_MARGIN_M = 0.3
FAR_MAX_BEARING_RAD = 0.5     # a far person well off to the side may be turned to first
BUMP_REACTION_S = 0.5         # bag s from the first pressed bump message to the zero Twist
NODE_EXIT_WAIT_S = 5.0


def bags_dir():
    return os.environ.get('WARMUP_BAGS') or DEFAULT_BAGS


def sign(x):
    return (x > 0.0) - (x < 0.0)


class Commands(object):
    """(bag time s, linear, angular) of every Twist on a topic."""

    def __init__(self, topic):
        self.topic = topic
        self.items = []
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, Twist, self.on_cmd, queue_size=50)

    def on_cmd(self, msg):
        with self.lock:
            self.items.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def get(self):
        with self.lock:
            return list(self.items)


class Timeline(object):
    """Reference rows (t, ...) in bag time; at(t) is the latest row not after t, if fresh."""

    def __init__(self, rows):
        self.rows = sorted(rows, key=lambda r: r[0])
        self.times = [r[0] for r in self.rows]

    def at(self, t):
        i = bisect.bisect_right(self.times, t) - 1
        if i < 0 or t - self.times[i] > MAX_SCAN_AGE_S:
            return None
        return self.rows[i]


def wall_reference(path, side):
    """Timeline of (t, distance_m, angle_rad, ahead_m) of the wall on `side`, one row per
    scan (bag time); distance and angle None where no wall is seen on that side."""
    import rosbag
    finder = wallp.WallFinder()
    half_width = neato.ROBOT_RADIUS_M + STRIP_MARGIN_M
    rows = []
    laser_pose = neato.LASER_POSE
    with rosbag.Bag(path) as bag:
        for topic, msg, stamp in bag.read_messages(topics=['/scan', '/tf']):
            if topic == '/tf':
                for tr in msg.transforms:
                    if tr.child_frame_id.lstrip('/') == neato.LASER_FRAME:
                        q = tr.transform.rotation
                        laser_pose = (tr.transform.translation.x, tr.transform.translation.y,
                                      yaw_from_quaternion(q.x, q.y, q.z, q.w))
                continue
            xy = neato.scan_from_msg(msg, laser_pose).xy
            wall = finder.compute(xy, sector_rad=wallp.SIDE_SECTORS[side])
            ahead = wallp.free_ahead_m(xy, half_width)
            if wall is not None and (wall.foot_xy[1] > 0.0) == (side == wallp.LEFT):
                rows.append((stamp.to_sec(), wall.distance_m, wall.angle_rad, ahead))
            else:
                rows.append((stamp.to_sec(), None, None, ahead))
    return Timeline(rows)


def person_reference(path):
    """Timeline of (t, range_m, bearing_rad) of the tracked person (None, None when none)."""
    import rosbag
    analysis, _ = analyse_bag(path)
    with rosbag.Bag(path) as bag:
        start = bag.get_start_time()
    rows = []
    for r in analysis.rows:
        if r['person_x_m'] == '':
            rows.append((start + r['t'], None, None))
        else:
            rows.append((start + r['t'], math.hypot(r['person_x_m'], r['person_y_m']),
                         math.atan2(r['person_y_m'], r['person_x_m'])))
    return Timeline(rows)


def bag_bump_type(path):
    """The message type of the recording's /bump, or None."""
    import rosbag
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info().topics.get('/bump')
    return info.msg_type if info else None


def first_bump_s(path):
    """(bag time, s since the bag's start) of the first bump message with a switch pressed,
    or (None, None)."""
    import rosbag
    with rosbag.Bag(path) as bag:
        start = bag.get_start_time()
        for _, msg, stamp in bag.read_messages(topics=['/bump']):
            if neato.any_pressed(neato.bump_from_msg(msg)):
                return stamp.to_sec(), stamp.to_sec() - start
    return None, None


def bag_duration_s(path):
    import rosbag
    with rosbag.Bag(path) as bag:
        return bag.get_end_time() - bag.get_start_time()


def moving(cmd):
    return abs(cmd[1]) > MOVE_EPS or abs(cmd[2]) > MOVE_EPS


def json_safe(value):
    """NaN (a share of nothing) as null, so the figures line is strict JSON."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def share(hits, total):
    return float(hits) / total if total else float('nan')


class ReplayTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('replay_test')
        cls.bag_name = rospy.get_param('~bag')
        cls.mode = rospy.get_param('~mode')
        cls.rate = float(rospy.get_param('~rate', DEFAULT_RATE))
        cls.bag = os.path.join(bags_dir(), cls.bag_name)

    def setUp(self):
        if not os.path.isfile(self.bag):
            why = ('recording %s not found (set WARMUP_BAGS to the folder of the .bag files)'
                   % os.path.abspath(self.bag))
            rospy.logwarn('SKIPPED: ' + why)
            sys.stderr.write('SKIPPED: ' + why + '\n')
            simtest.skip(self, why)     # counted as skipped: rosunit's XML shows a pass

    # --- running the recording ------------------------------------------------------------

    def wait_for_nodes(self, nodes):
        """Until every node subscribes to its scan, odom and bump (wall clock)."""
        master = rosgraph.Master('/replay_test')
        deadline = time.time() + NODE_WAIT_S
        missing = None
        while time.time() < deadline:
            _, subs, _ = master.getSystemState()
            subscribers = {topic: set(names) for topic, names in subs}
            missing = [(node, topic) for node, prefix in nodes for topic in ('scan', 'odom', 'bump')
                       if node not in subscribers.get(prefix + topic, ())]
            if not missing:
                return
            time.sleep(0.2)
        self.fail('nodes not subscribed after %.0f s: %r' % (NODE_WAIT_S, missing))

    def play(self):
        """rosbag play the recording, the recorded cmd_vel remapped away; returns when it ends."""
        cmd = (['rosbag', 'play', '--clock', '-q', '-r', str(self.rate), self.bag, '--topics']
               + list(PLAY_TOPICS) + ['/cmd_vel:=' + RECORDED_CMD]
               + (['/bump:=' + BUMP_2017_TOPIC] if bag_bump_type(self.bag) == neato.BUMP_TYPE_2017
                  else []))
        limit = bag_duration_s(self.bag) / self.rate + PLAY_MARGIN_S
        proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                start_new_session=True)
        try:
            rc = proc.wait(timeout=limit)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout=10)
            self.fail('rosbag play did not finish in %.0f s' % limit)
        self.assertEqual(rc, 0, 'rosbag play exited %d' % rc)
        time.sleep(SETTLE_S)

    def check_limits(self, commands, label):
        for t, v, w in commands:
            self.assertTrue(all_finite(v, w), '%s: non-finite command at %.2f' % (label, t))
            self.assertLessEqual(abs(v), neato.MAX_LINEAR_MPS + LIMIT_EPS, label)
            self.assertLessEqual(abs(w), neato.MAX_ANGULAR_RADPS + LIMIT_EPS, label)
            left, right = neato.wheel_speeds(v, w)
            self.assertAlmostEqual(0.5 * (left + right), v, delta=LIMIT_EPS,
                                   msg='%s: beyond the wheel limit at %.2f' % (label, t))

    def report(self, figures):
        figures = dict(figures, bag=self.bag_name, mode=self.mode, rate=self.rate)
        print('REPLAY_FIGURES ' + json.dumps(json_safe(figures), sort_keys=True))
        sys.stdout.flush()

    # --- the modes --------------------------------------------------------------------------

    def test_replay(self):
        getattr(self, 'replay_' + self.mode)()

    def replay_wall(self):
        side = rospy.get_param('~side')
        nodes = []
        for item in rospy.get_param('~nodes').split(','):
            ns, distance = item.split(':')
            nodes.append((ns.strip('/'), float(distance)))
        reference = wall_reference(self.bag, side)
        recorded = Commands(RECORDED_CMD)
        listeners = {ns: Commands('/%s/cmd_vel' % ns) for ns, _ in nodes}
        self.wait_for_nodes([('/%s/wall_follow' % ns, '/') for ns, _ in nodes])
        self.play()
        figures = {'recorded_commands': len(recorded.get()), 'side': side}
        problems = []
        for ns, distance_m in nodes:
            commands = listeners[ns].get()
            self.check_limits(commands, ns)
            agree = samples = 0
            for t, v, w in commands:
                ref = reference.at(t)
                if ref is None or ref[1] is None:
                    continue
                _, d, angle, ahead = ref
                if abs(angle) >= PARALLEL_RAD or ahead <= CLEAR_AHEAD_M or \
                        abs(d - distance_m) <= DIST_MARGIN_M:
                    continue
                expected = wallp.SIDE_SIGN[side] * sign(d - distance_m)  # + = turn left
                samples += 1
                agree += abs(w) > TURN_EPS_RADPS and sign(w) == expected
            wall_distances = [r[1] for r in reference.rows if r[1] is not None]
            figures[ns] = {'distance_m': distance_m, 'commands': len(commands),
                           'moving': sum(moving(c) for c in commands), 'samples': samples,
                           'agree': share(agree, samples),
                           'recorded_wall_median_m': sorted(wall_distances)[
                               len(wall_distances) // 2] if wall_distances else None,
                           'expected_turn': 'toward the wall' if
                           (sorted(wall_distances)[len(wall_distances) // 2] > distance_m)
                           else 'away from the wall'}
            if samples < MIN_SAMPLES:
                problems.append('%s: only %d commands with a parallel wall off distance_m '
                                '(need %d)' % (ns, samples, MIN_SAMPLES))
            elif share(agree, samples) < MIN_AGREE:
                problems.append('%s: turns the right way in %.0f %% of %d commands (need %.0f %%)'
                                % (ns, 100 * share(agree, samples), samples, 100 * MIN_AGREE))
        self.report(figures)
        self.assertGreater(figures['recorded_commands'], 0,
                           'nothing on %s: the remap of the recorded cmd_vel failed' % RECORDED_CMD)
        self.assertEqual(problems, [], '; '.join(problems))

    def person_figures(self, commands, reference, follow_m):
        steer = steer_ok = far = far_ok = tracked = following = 0
        for t, v, w in commands:
            ref = reference.at(t)
            if ref is None or ref[1] is None:
                continue
            tracked += 1
            if not moving((t, v, w)):
                continue
            following += 1
            _, rng, bearing = ref
            if abs(bearing) > BEARING_MIN_RAD:
                steer += 1
                steer_ok += abs(w) > TURN_EPS_RADPS and sign(w) == sign(bearing)
            if rng > follow_m + FAR_MARGIN_M and abs(bearing) < FAR_MAX_BEARING_RAD:
                far += 1
                far_ok += v > 0.0
        return {'commands': len(commands), 'tracked': tracked, 'following': following,
                'following_share': share(following, tracked),
                'steer_samples': steer, 'steer_agree': share(steer_ok, steer),
                'far_samples': far, 'far_forward': share(far_ok, far)}

    def replay_person(self):
        follow_m = float(rospy.get_param('~follow_m'))
        node = rospy.get_param('~node', '/person_follow')
        reference = person_reference(self.bag)
        recorded = Commands(RECORDED_CMD)
        mine = Commands('/cmd_vel')
        self.wait_for_nodes([(node, '/')])
        self.play()
        commands = mine.get()
        self.check_limits(commands, node)
        figures = self.person_figures(commands, reference, follow_m)
        figures.update(recorded_commands=len(recorded.get()), follow_m=follow_m)
        self.report(figures)
        self.assertGreater(figures['recorded_commands'], 0,
                           'nothing on %s: the remap of the recorded cmd_vel failed' % RECORDED_CMD)
        self.assertGreaterEqual(figures['following_share'], MIN_FOLLOWING, figures)
        self.assertGreaterEqual(figures['steer_samples'], MIN_SAMPLES, figures)
        self.assertGreaterEqual(figures['steer_agree'], MIN_AGREE, figures)
        self.assertGreaterEqual(figures['far_samples'], MIN_SAMPLES, figures)
        self.assertGreaterEqual(figures['far_forward'], MIN_AGREE, figures)

    def replay_person_bump(self):
        follow_m = float(rospy.get_param('~follow_m'))
        node = rospy.get_param('~node', '/person_follow')
        bump_s, bump_rel_s = first_bump_s(self.bag)
        self.assertIsNotNone(bump_s, 'the recording has no bump')
        reference = person_reference(self.bag)
        recorded = Commands(RECORDED_CMD)
        mine = Commands('/cmd_vel')
        self.wait_for_nodes([(node, '/')])
        self.play()
        commands = mine.get()
        self.check_limits(commands, node)
        before = [c for c in commands if c[0] < bump_s]
        reaction = [c for c in commands if bump_s <= c[0] <= bump_s + BUMP_REACTION_S]
        after = [c for c in commands if c[0] > bump_s + BUMP_REACTION_S]
        stops = [c for c in reaction if not moving(c)]
        # the master keeps a node's name after it exits: ask the node itself
        deadline = time.time() + NODE_EXIT_WAIT_S
        alive = True
        while alive and time.time() < deadline:
            alive = rosnode.rosnode_ping(node, max_count=1, verbose=False)
            if alive:
                time.sleep(0.2)
        figures = self.person_figures(before, reference, follow_m)
        figures.update(recorded_commands=len(recorded.get()), follow_m=follow_m,
                       first_bump_s=bump_rel_s,
                       moving_before_bump=sum(moving(c) for c in before),
                       stop_delay_s=(stops[0][0] - bump_s) if stops else None,
                       moving_after_bump=sum(moving(c) for c in after),
                       commands_after_bump=len(after), node_ended=not alive)
        self.report(figures)
        self.assertGreater(figures['recorded_commands'], 0,
                           'nothing on %s: the remap of the recorded cmd_vel failed' % RECORDED_CMD)
        self.assertTrue(stops, 'no zero Twist within %.1f s of the bump' % BUMP_REACTION_S)
        self.assertEqual(figures['moving_after_bump'], 0, 'moving commands after the bump')
        self.assertTrue(figures['node_ended'], '%s still running after the bump' % node)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'replay', ReplayTest)
