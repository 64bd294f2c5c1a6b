"""What every behaviour shares: params read once, sensor callbacks, stale-data stop, publishing.

A behaviour subclasses Controller and writes:
  NAME      its name, for logs
  PARAMS    its own Param table (added to COMMON_PARAMS)
  NEEDS     which inputs must be fresh before it may move: any of 'odom', 'scan' (needs()
            returns them; drive_square's grow to the scan once one has come)
  BLIND_IS_UNUSABLE  whether a scan with too few returns stops it (default True)
  step(now_s) -> (linear_mps, angular_radps), or a string outcome to end run()
  draw()    -> a list of Markers (optional)
  reset()   forget the behaviour's progress (call super().reset())

The base turns messages into plain data: `self.pose` (x, y, yaw in odom), `self.scan`
(neato.Scan, points in base_link), `self.bump` (neato.Bump); `points_now()` gives the
latest scan's points (or a ScanMemory's) as seen from where the robot is now.
run() loops at ~rate_hz, stops the robot (zero Twist) whenever a needed input is stale or
unusable, and
always sends a zero Twist when it ends, however it ends.

What counts as unusable: no message yet or none for ~stale_s; a scan that cannot be read,
in a frame with no transform to base_link, or with fewer than ~min_valid_beams returns
(a blind laser, unless BLIND_IS_UNUSABLE is false); an odometry pose that is not finite.
Odometry spikes are dropped and odometry resets absorbed (perception/odometry.py), so
`self.pose` is continuous. No rospy.init_node here: the state machine builds several
controllers inside one node.

Common params (each read once at construction, under `param_ns`, default '~'):
  rate_hz (default 10)        control loop rate, at least MIN_RATE_HZ (4): cmd_guard's
                              timeout stops the robot 0.5 s after the last command
  stale_s (default 1.0)       an input older than this stops the robot
  max_linear_mps (0.3)        speed limit forward/back
  max_angular_radps (2.0)     turn rate limit
  min_valid_beams (1)         a scan with fewer returns stops the robot: by default only an
                              all-missing scan (a real room gives 65 to 155 returns of 361)
"""
import math
import threading

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Int8MultiArray
from visualization_msgs.msg import MarkerArray

from warmup_project import neato, ros_node
from warmup_project.controllers.io import RosIO
from warmup_project.geometry import Pose2D, yaw_from_quaternion, all_finite
from warmup_project.params import Param, read_params
from warmup_project.perception.odometry import (ODOM_CHILD_FRAMES, ODOM_PARENT_FRAMES,
                                                OdomContinuity, PoseHistory)
from warmup_project.perception.scan_memory import reframe_points

MIN_RATE_HZ = 4.0           # commands at least this often: cmd_guard's ~timeout_s (0.5 s) stops
                            # the robot between two of them otherwise (stop and go)
COMMON_PARAMS = (
    Param('rate_hz', 10.0, 'control loop rate, Hz', low=MIN_RATE_HZ, high=100.0),
    Param('stale_s', 1.0, 'an input older than this stops the robot, s', low=0.05, high=30.0),
    Param('max_linear_mps', neato.MAX_LINEAR_MPS, 'forward/back speed limit, m/s',
          low=0.0, high=neato.MAX_LINEAR_MPS, low_open=True),
    Param('max_angular_radps', 2.0, 'turn rate limit, rad/s',
          low=0.0, high=neato.MAX_ANGULAR_RADPS, low_open=True),
    Param('min_valid_beams', 1, 'a scan with fewer returns than this is a blind laser',
          low=0, high=neato.SCAN_BEAMS),
)

WARN_PERIOD_S = 2.0       # throttle for repeated warnings
# every outcome a controller's run() (and the state machine) can end with: the one place
DONE = 'done'
PREEMPTED = 'preempted'
BUMPED = 'bumped'
ABORTED = 'aborted'         # the behaviour cannot run (no terminal, a controller's bug)
UNREACHABLE = 'unreachable'  # no way to the goal (obstacle_avoid's planner): stopped there


class Controller(object):
    NAME = 'controller'
    PARAMS = ()
    NEEDS = ('odom', 'scan')
    BLIND_IS_UNUSABLE = True    # a scan with fewer than ~min_valid_beams returns stops it

    def __init__(self, param_ns='~', overrides=None, subscribe=True, cmd_topic='cmd_vel',
                 marker_topic=None, io=None):
        # io: the clock, topics and params (controllers/io.py); RosIO unless the evaluator's
        # lockstep runner gives its own
        self.io = io if io is not None else RosIO()
        self.params = read_params(COMMON_PARAMS + tuple(self.PARAMS), self.io.get_param,
                                  prefix=param_ns, overrides=overrides)
        self.pose = None            # Pose2D in odom, from the latest usable odometry
        self.odom_time_s = None     # ROS time it arrived
        self.scan = None            # neato.Scan, points in base_link
        self.scan_time_s = None     # ROS time it arrived
        self.scan_pose = None       # the pose at its stamp: where its points were seen from
        self.scan_laser_pose = None  # (x, y, yaw) of its laser in base_link, as it was read
        self.bump = neato.NO_BUMP
        self.bump_time_s = None
        self._fault = {}            # input -> why it is unusable now
        self._laser_poses = {}      # frame_id -> (x, y, yaw) in base_link
        self._odom = OdomContinuity()
        self._history = PoseHistory()
        self.cmd_pub = self.io.publisher(cmd_topic, Twist)
        self._cmd_lock = threading.RLock()      # publish() against the shutdown hook's stop()
        self.marker_pub = self.io.publisher(marker_topic or (self.NAME + '/markers'),
                                            MarkerArray)
        self._subs = []
        if subscribe:
            self.io.listen_tf()
            self._subs = [self.io.subscribe('odom', Odometry, self.on_odom),
                          self.io.subscribe('scan', LaserScan, self.on_scan),
                          self.io.subscribe('bump', Int8MultiArray, self.on_bump)]
        self.io.on_shutdown(self.stop)

    # --- callbacks: store the latest data as plain numbers ---------------------------

    def on_odom(self, msg):
        # a second robot's odometry on the same topic (seen in the recordings) names other
        # frames: it is not ours (continuity is OdomContinuity's, below)
        child = (msg.child_frame_id or '').lstrip('/') or ODOM_CHILD_FRAMES[0]
        parent = (msg.header.frame_id or '').lstrip('/') or ODOM_PARENT_FRAMES[0]
        if child not in ODOM_CHILD_FRAMES or parent not in ODOM_PARENT_FRAMES:
            rospy.logwarn_throttle(WARN_PERIOD_S, '%s: odometry of %r in %r ignored: not this '
                                   "robot's (want %s in %s)" % (
                                       self.NAME, child, parent, '/'.join(ODOM_CHILD_FRAMES),
                                       '/'.join(ODOM_PARENT_FRAMES)))
            return
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = yaw_from_quaternion(q.x, q.y, q.z, q.w)
        if not all_finite(p.x, p.y, yaw):
            self._fault['odom'] = 'odometry pose is not finite (x=%r, y=%r, yaw=%r)' % (
                p.x, p.y, yaw)
            return
        now_s = self.io.now_s()
        # jumps are judged against the time the pose was true (its stamp), not its arrival:
        # a node that lags receives two poses close together that were measured far apart
        stamp_s = msg.header.stamp.to_sec() or now_s
        pose = self._odom.update(stamp_s, Pose2D(p.x, p.y, yaw))
        if pose is None:
            rospy.logwarn_throttle(WARN_PERIOD_S, '%s: odometry jumped to (%.2f, %.2f); held '
                                   'back until it is confirmed' % (self.NAME, p.x, p.y))
            return
        self._fault.pop('odom', None)
        self._history.add(stamp_s, pose)
        self.pose = pose
        self.odom_time_s = now_s

    def on_scan(self, msg):
        laser_pose = self._laser_pose(msg.header.frame_id)
        if laser_pose is None:
            self._fault['scan'] = ('no transform from base_link to the scan frame %r'
                                   % msg.header.frame_id)
            return
        try:
            scan = neato.scan_from_msg(msg, laser_pose)
        except (neato.ScanError, ValueError, TypeError) as err:
            self._fault['scan'] = 'scan refused: %s' % err
            return
        if len(scan) < self.params.min_valid_beams and self.BLIND_IS_UNUSABLE:
            self._fault['scan'] = ('the laser is blind: %d returns of %d beams (need %d)'
                                   % (len(scan), scan.beams, self.params.min_valid_beams))
        else:
            self._fault.pop('scan', None)
        # the pose at the scan's stamp, not the latest one: when the machine is busy the two
        # callbacks run late and in either order
        seen_from = self._history.at(msg.header.stamp.to_sec()) or self.pose
        self.scan, self.scan_time_s, self.scan_pose = scan, self.io.now_s(), seen_from
        self.scan_laser_pose = laser_pose

    def on_bump(self, msg):
        """The Noetic driver's std_msgs/Int8MultiArray (a 2017 driver's neato_node/Bump comes
        through bump_relay)."""
        try:
            self.bump = neato.bump_from_msg(msg)
        except (AttributeError, TypeError, ValueError) as err:   # malformed: never fatal
            rospy.logwarn_throttle(WARN_PERIOD_S, '%s: bump message refused: %s'
                                   % (self.NAME, err))
            return
        self.bump_time_s = self.io.now_s()
        if neato.any_pressed(self.bump):
            self.on_bump_pressed()

    def on_bump_pressed(self):
        """Called from the bump callback while any switch is pressed; override to react."""

    def watch_stuck_switches(self, now_s, reflex):
        """Tell reflex (a control.bump_reaction.BumpReaction) when the switches have opened,
        and warn (throttled) while it takes them as stuck: pressed through its back-offs
        since their first press, ignored until they release."""
        if not neato.any_pressed(self.bump):
            reflex.release()
        elif reflex.stuck(now_s):
            rospy.logwarn_throttle(WARN_PERIOD_S, '%s: the bump switches %s have read pressed '
                                   'for %.1f s, through the bump reflex: taken as stuck and '
                                   'ignored until they release' % (
                                       self.NAME, neato.pressed_names(self.bump),
                                       now_s - reflex.pressed_since_s))

    def _laser_pose(self, frame_id):
        if frame_id in self._laser_poses:
            return self._laser_poses[frame_id]
        pose = self.io.transform(neato.BASE_FRAME, frame_id)
        if pose is None and frame_id == neato.LASER_FRAME:
            pose = neato.LASER_POSE     # the Neato's fixed mount, until TF arrives
            rospy.logwarn_throttle(WARN_PERIOD_S * 5, '%s: no TF for %s yet; using the '
                                   'Neato mount %r' % (self.NAME, frame_id, pose))
            return pose                 # not cached: prefer TF once it is there
        if pose is not None:
            self._laser_poses[frame_id] = pose
        return pose

    # --- what a behaviour reads ----------------------------------------------------------

    def refuse_scan(self, why):
        """Take the latest scan as unusable, for a reason of the behaviour's own (call it from
        on_scan, after the base's): the robot stops as for a scan that cannot be read, until
        a scan comes that the behaviour does not refuse."""
        self._fault['scan'] = why

    def input_fault(self, need):
        """Why the latest message of an input ('odom', 'scan') was unusable, or None: a fault
        stays until a usable message comes (staleness is not one: see unusable())."""
        return self._fault.get(need)

    def seen_from(self):
        """The odom pose the latest scan was seen from (the pose now until one is known)."""
        return self.scan_pose or self.pose

    def points_now(self, now_s, memory=None):
        """The latest scan's returns in base_link as the robot stands now (the loop runs
        faster than the laser); given a ScanMemory, the returns of its last window_s of scans."""
        if memory is None or memory.window_s <= 0.0:
            return reframe_points(self.scan.xy, self.seen_from(), self.pose)
        memory.add(self.scan_time_s, self.seen_from(), self.scan.xy)
        return memory.points(now_s, self.pose)

    # --- what a behaviour writes ---------------------------------------------------------

    def step(self, now_s):
        raise NotImplementedError

    def draw(self):
        return []

    def reset(self):
        """Forget progress; keep the latest sensor data."""

    # --- the loop ----------------------------------------------------------------------

    def needs(self):
        """The inputs that must be usable now before the robot may move (NEEDS by default)."""
        return self.NEEDS

    def unusable(self, now_s):
        """Why the robot may not move now (a string), or None when every needed input is fresh."""
        for need in self.needs():
            if need in self._fault:
                return self._fault[need]
            stamp = self.odom_time_s if need == 'odom' else self.scan_time_s
            if stamp is None:
                return 'no %s received yet' % need
            if stamp > now_s:          # time moved backwards (a sim reset): restart the clock
                stamp = now_s
                if need == 'odom':
                    self.odom_time_s = now_s
                else:
                    self.scan_time_s = now_s
            if now_s - stamp > self.params.stale_s:
                return '%s is stale (%.1f s old, limit %.1f s)' % (need, now_s - stamp,
                                                                    self.params.stale_s)
        return None

    def stopped_for(self, now_s, waited_s, why):
        """Called while run() holds the robot still for unusable data (why), waited_s so far:
        an outcome string ends run(); None (the default) waits on."""
        return None

    def begin(self):
        """Called as run() starts; override to set up what a run needs (call super().begin())."""

    def run(self, preempt=None):
        """Control until step() returns an outcome, preempt() is true, or the io shuts down.

        Returns the outcome string (DONE, BUMPED, ...), or PREEMPTED.
        """
        self.begin()
        rate = self.io.rate(self.params.rate_hz)
        outcome = PREEMPTED
        waiting_since = None
        try:
            while not self.io.is_shutdown():
                if preempt is not None and preempt():
                    break
                now_s = self.io.now_s()
                why = self.unusable(now_s)
                if why is not None:
                    self.stop()
                    if waiting_since is None:
                        waiting_since = now_s
                    # a short start-up wait is normal; say it only once it lasts
                    if now_s - waiting_since > self.params.stale_s:
                        rospy.logwarn_throttle(WARN_PERIOD_S, '%s: stopped: %s' % (self.NAME, why))
                    result = self.stopped_for(now_s, now_s - waiting_since, why)
                    if isinstance(result, str):
                        outcome = result
                        break
                else:
                    waiting_since = None
                    result = self.step(now_s)
                    if isinstance(result, str):
                        outcome = result
                        break
                    self.publish(*result)
                if self.marker_pub is not None:
                    markers = self.draw()
                    if markers:
                        self.marker_pub.publish(MarkerArray(markers=markers))
                try:
                    rate.sleep()
                except rospy.ROSTimeMovedBackwardsException:
                    rospy.logwarn('%s: time moved backwards; carrying on' % self.NAME)
                    rate = self.io.rate(self.params.rate_hz)
        except rospy.ROSInterruptException:
            pass
        finally:
            self.stop()
        return outcome

    def publish(self, linear_mps, angular_radps):
        """Send a command, clamped to the params' limits and the driver's wheel limit; once
        the run is over (a shutdown has begun), a stop instead."""
        v, w = neato.clamp_twist(linear_mps, angular_radps, self.params.max_linear_mps,
                                 self.params.max_angular_radps)
        if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
            rospy.logwarn_throttle(WARN_PERIOD_S, '%s: non-finite command (%r, %r) replaced '
                                   'by a stop' % (self.NAME, linear_mps, angular_radps))
        # the check and the send are one step: the shutdown hook's stop (another thread)
        # comes either before the check, and this becomes a stop, or after this command
        with self._cmd_lock:
            if self.io.is_shutdown():
                v = w = 0.0
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = v, w
            self.cmd_pub.publish(cmd)

    def stop(self):
        """A zero Twist; safe to call during shutdown."""
        with self._cmd_lock:
            try:
                self.cmd_pub.publish(Twist())
            except Exception:   # publishing after the node has shut down: nothing to stop
                pass

    def close(self):
        """Unsubscribe (the state machine keeps controllers alive; tests build many)."""
        for s in self._subs:
            s.unregister()
        self._subs = []


def run_node(controller_class, node_name):
    """The whole of a behaviour's script: init the node, build the controller, run it.

    A bad parameter ends the node with a message naming it and exit status 2 (ros_node).
    """
    outcome = ros_node.run_node(node_name, lambda: controller_class().run)
    rospy.loginfo('%s: finished (%s)' % (node_name, outcome))
    return outcome
