"""simtest: a small harness for rostests against neato_sim.

Import it from a rostest script in this folder:

    import os, sys
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import simtest

and, after rospy.init_node(...):

    simtest.wait_for_sim()                   # /clock runs and the sim's services are up
    truth = simtest.GroundTruth()            # records sim/ground_truth from now on
    simtest.reset_sim()                      # robot, odom, person back to their start
    cmd = simtest.command_publisher()        # cmd_vel publisher, connected
    simtest.drive(cmd, 0.2, 0.0, 2.0)        # drive 2 s of sim time, then stop
    x, y, yaw = truth.pose()                 # the true pose now, world frame
    bumps = simtest.Recorder('bump', Int8MultiArray)
    simtest.press_bump()

Time: everything here counts sim time (rospy.sleep with /use_sim_time; a clock going backwards
does not end a sleep_sim early) except the
`timeout_wall_s` of the wait functions, which count wall time so that a stopped
clock fails a test instead of hanging it. Every launch file sets /use_sim_time, so
the test node runs on sim time too.

Names are relative: a test in a namespace or with remappings finds its topics.
"""
import json
import math
import os
import threading
import time

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty, Trigger

from warmup_project.geometry import yaw_from_quaternion

DEFAULT_WAIT_WALL_S = 30.0
# tools/run_tests.py counts each line of this file as a skipped case (rosunit's XML cannot);
# it gives each rostest a file of its own (WARMUP_KNOWN_FAILURES)
KNOWN_FAILURES_PATH = os.environ.get('WARMUP_KNOWN_FAILURES') or os.path.join(
    os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))),
    'artifacts', 'known_failures.txt')
POLL_WALL_S = 0.01


def wait_for_sim(timeout_wall_s=DEFAULT_WAIT_WALL_S):
    """Block until sim time advances and sim/reset answers; raise AssertionError if not."""
    deadline = time.time() + timeout_wall_s
    rospy.wait_for_service('sim/reset', timeout=timeout_wall_s)
    rospy.wait_for_service('sim/press_bump', timeout=max(0.1, deadline - time.time()))
    start = rospy.get_time()
    while rospy.get_time() <= start or rospy.get_time() == 0.0:
        if time.time() > deadline:
            raise AssertionError('sim time did not advance within %.0f s of wall time'
                                 % timeout_wall_s)
        time.sleep(POLL_WALL_S)


def wait_until(predicate, timeout_wall_s=DEFAULT_WAIT_WALL_S, what='condition'):
    """Poll predicate() until it is true; AssertionError naming `what` after the timeout."""
    deadline = time.time() + timeout_wall_s
    while not predicate():
        if time.time() > deadline or rospy.is_shutdown():
            raise AssertionError('timed out after %.0f s (wall) waiting for %s'
                                 % (timeout_wall_s, what))
        time.sleep(POLL_WALL_S)


def sleep_sim(seconds):
    """Sleep this many seconds of sim time; if the clock goes backwards meanwhile (neato_sim's
    clock_back fault), the sleep carries on from the new time for what was left."""
    left = float(seconds)
    while left > 0.0:
        start = rospy.get_time()
        try:
            rospy.sleep(rospy.Duration.from_sec(left))
            return
        except rospy.ROSTimeMovedBackwardsException:
            left -= max(0.0, rospy.get_time() - start)    # time before the jump is not known
            left = max(0.0, left - POLL_WALL_S)


def reset_sim():
    """Call sim/reset: robot, odometry and person back to their start, command zeroed."""
    rospy.wait_for_service('sim/reset', timeout=DEFAULT_WAIT_WALL_S)
    rospy.ServiceProxy('sim/reset', Empty)()


def reset_odom():
    """Call reset_odom (the driver's service): odometry and encoders to zero."""
    rospy.wait_for_service('reset_odom', timeout=DEFAULT_WAIT_WALL_S)
    rospy.ServiceProxy('reset_odom', Empty)()


def press_bump():
    """Call sim/press_bump: both front switches close for 0.2 s of sim time."""
    rospy.wait_for_service('sim/press_bump', timeout=DEFAULT_WAIT_WALL_S)
    return rospy.ServiceProxy('sim/press_bump', Trigger)()


def score_report():
    """The scorer's figures now (score/report, a JSON object in the Trigger's message)."""
    rospy.wait_for_service('score/report', timeout=DEFAULT_WAIT_WALL_S)
    return json.loads(rospy.ServiceProxy('score/report', Trigger)().message)


class Recorder(object):
    """Keeps every message of a topic from now on, with the sim time it came at.

    messages: list of (receive time s, msg); latest(): the last msg or None;
    wait_for(count): block until that many messages came; clear(): forget them.
    """

    def __init__(self, topic, msg_type, queue_size=100):
        self.topic = topic
        self.lock = threading.Lock()
        self.messages = []
        self.sub = rospy.Subscriber(topic, msg_type, self._on_msg, queue_size=queue_size)

    def _on_msg(self, msg):
        with self.lock:
            self.messages.append((rospy.get_time(), msg))

    def latest(self):
        with self.lock:
            return self.messages[-1][1] if self.messages else None

    def count(self):
        with self.lock:
            return len(self.messages)

    def clear(self):
        with self.lock:
            self.messages = []

    def snapshot(self):
        with self.lock:
            return list(self.messages)

    def wait_for(self, count=1, timeout_wall_s=DEFAULT_WAIT_WALL_S):
        wait_until(lambda: self.count() >= count, timeout_wall_s,
                   '%d messages on %s' % (count, self.topic))
        return self.latest()

    def unregister(self):
        self.sub.unregister()


def pose_of(odometry):
    """(x, y, yaw) of a nav_msgs/Odometry."""
    p, q = odometry.pose.pose.position, odometry.pose.pose.orientation
    return p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w)


class GroundTruth(Recorder):
    """Records sim/ground_truth. pose(): the latest true (x, y, yaw) in world;
    twist(): the latest true (v, w) in base_link; path(): [(stamp s, x, y, yaw)]."""

    def __init__(self, topic='sim/ground_truth'):
        super(GroundTruth, self).__init__(topic, Odometry, queue_size=1000)

    def pose(self, fresh=True):
        """The latest true pose; with fresh, waits for a message newer than the call."""
        if fresh:
            n = self.count()
            self.wait_for(n + 1)
        msg = self.latest()
        return pose_of(msg) if msg is not None else None

    def twist(self):
        msg = self.wait_for(1)
        return msg.twist.twist.linear.x, msg.twist.twist.angular.z

    def path(self):
        return [(m.header.stamp.to_sec(),) + pose_of(m) for _, m in self.snapshot()]

    def path_length_m(self):
        path = self.path()
        return sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(path, path[1:]))


def command_publisher(topic='cmd_vel', timeout_wall_s=DEFAULT_WAIT_WALL_S):
    """A Twist publisher on topic, returned once the simulator has subscribed."""
    pub = rospy.Publisher(topic, Twist, queue_size=10)
    wait_until(lambda: pub.get_num_connections() > 0, timeout_wall_s,
               'a subscriber on %s' % topic)
    return pub


def twist(linear_mps=0.0, angular_radps=0.0):
    msg = Twist()
    msg.linear.x, msg.angular.z = linear_mps, angular_radps
    return msg


def drive(pub, linear_mps, angular_radps, sim_seconds, stop=True):
    """Command (linear, angular) for sim_seconds of sim time, then a zero Twist if stop."""
    pub.publish(twist(linear_mps, angular_radps))
    sleep_sim(sim_seconds)
    if stop:
        pub.publish(twist())


def wall_seconds_for(sim_seconds):
    """How many wall seconds sim_seconds of sim time take now: (wall s, sim s) measured."""
    wall0, sim0 = time.time(), rospy.get_time()
    sleep_sim(sim_seconds)
    return time.time() - wall0, rospy.get_time() - sim0


def known_failure(test, what, why):
    """Report a failure whose cause is known and documented: it is printed and counted as
    skipped, never as passed, by tools/run_tests.py. Use only with an issue that says why."""
    _skip(test, 'known failure: %s: %s: %s' % (test.id(), what, why))


def skip(test, why):
    """Skip a test that cannot run here (a recording not found): counted as skipped, not
    as passed (rosunit's XML shows a skip as a pass), by tools/run_tests.py."""
    _skip(test, 'skipped: %s: %s' % (test.id(), why))


def _skip(test, line):
    os.makedirs(os.path.dirname(KNOWN_FAILURES_PATH), exist_ok=True)
    with open(KNOWN_FAILURES_PATH, 'a') as f:
        f.write(line.replace('\n', ' ') + '\n')
    test.skipTest(line)
