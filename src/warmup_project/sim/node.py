"""neato_sim: the ROS face of the simulator, speaking like the Neato's Noetic driver.

All the physics lives in world.py, robot.py, person.py and laser.py; this node
only reads parameters, runs the clock, converts messages and answers services.

Parameters (private, read once at start; a bad one is fatal, named in the log):
  ~world          'room'   a name from the package's worlds/ or a path to a YAML world
  ~speed          1.0      real-time factor; 0 or negative = as fast as possible
  ~seed           0        seed of every random draw (laser noise, dropouts, odometry)
  ~noise          true     false: exact ranges, every beam in range returns, exact odometry
  ~no_return      'zero'   what a missing beam reads: 'zero' (0.0, the robot) or 'inf' (Gazebo)
  ~cmd_timeout_s  0.0      stop when no command came for this long (sim s); 0 = never (the driver)
  ~tick_s         0.01     simulation step, sim s, in (0, 0.05]
  ~clock_every    1        publish /clock every this many ticks (it must divide the ticks
                           between odometry messages, so that every message goes out with
                           a clock that covers its stamp). Every node on sim time takes
                           each /clock message, and rospy carries only a few thousand a
                           second: fewer of them let fast runs go faster
  ~faults         []       faults on a schedule: a list of {at_s, fault, duration_s, arg}
                           (sim/faults.py lists the faults, their defaults and what each does)

Subscribed (relative names, so remappable):
  cmd_vel  geometry_msgs/Twist           the driver's arithmetic (neato.wheel_speeds); kept until
                                         the next command (a zero Twist stops); NaN, inf and
                                         absurd values are refused with a throttled warning
  raw_vel  std_msgs/Float32MultiArray    [left, right] wheel speeds, m/s, scaled down together
                                         to the wheels' 0.3 m/s like cmd_vel
  sim/fault  std_msgs/String             a fault to inject now: "NAME [DURATION_S] [ARG]", or
                                         "clear" (grammar and faults: sim/faults.py); a command
                                         that cannot be read is logged and ignored
Published:
  /clock                 rosgraph_msgs/Clock  every ~clock_every ticks (launch files set
                                              /use_sim_time)
  odom                   nav_msgs/Odometry    ~20 Hz, odom -> base_link, pose covariance 0.1 x,y,z
  tf                     odom -> base_link with each odom; tf_static base_link -> base_laser_link
                         and world -> odom (the robot's start; re-sent on a reset)
  scan, stable_scan      sensor_msgs/LaserScan ~5 Hz, 361 beams, frame base_laser_link, scan_time
                         0.2, intensities 10.0; the same scan (taken in one instant, so the stamp
                         already matches the odometry)
  projected_stable_scan  sensor_msgs/PointCloud2  the scan's returns as x, y, z float32 in odom
  bump                   std_msgs/Int8MultiArray  [leftFront, leftSide, rightFront, rightSide]
  accel                  std_msgs/Float32MultiArray [x, y, z] g;  encoders: [left, right] m
  sim/ground_truth       nav_msgs/Odometry    world -> base_link, true twist in base_link, with odom
  sim/person             geometry_msgs/PoseStamped  the person's centre in world (if any), with odom
  sim/world              visualization_msgs/MarkerArray  latched: walls, obstacles, the robot body
  sim/person_marker      visualization_msgs/Marker  the legs, with each scan
  sim/contact            std_msgs/Int8MultiArray  the switches closed by the body touching something
                         (no injected fault, no sim/press_bump tap), with odom: what a test
                         judges real contacts by
  sim/faults             std_msgs/String, latched  the active faults ('none', or e.g.
                         'laser_blind 3 s'), on every change
Faults (sim/fault, ~faults) act only where sensor data leaves: publish_odometry, publish_scan
and the clock; ground truth, sim/contact and the physics are never touched.
Services:
  reset_odom      std_srvs/Empty    odometry and encoders to zero (the driver's)
  sim/reset       std_srvs/Empty    robot, odometry, person back to the start, command zeroed;
                                    sim time goes on forward (unlike Gazebo's reset_simulation:
                                    every test and recorder can keep its time base; the
                                    clock_back fault makes time go backwards on purpose)
  sim/press_bump  std_srvs/Trigger  both front switches closed for 0.2 s of sim time
Sim time starts at 0 and advances tick by tick (a clock_back fault moves the published clock
back, a clock_stop fault pauses it); with ~speed > 0 it follows the wall clock
times the speed (when the machine cannot keep up, it runs as fast as it can without bursts).
"""
import math
import sys
import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan, PointCloud2, PointField
from std_msgs.msg import Float32MultiArray, Int8MultiArray, String
from std_srvs.srv import Empty, EmptyResponse, Trigger, TriggerResponse
from visualization_msgs.msg import Marker, MarkerArray

from warmup_project import markers, neato
from warmup_project.geometry import Pose2D, compose, inverse, quaternion_from_yaw
from warmup_project.sim import faults as sim_faults
from warmup_project.sim.laser import Laser
from warmup_project.sim.person import Person
from warmup_project.sim.robot import Robot, switches_for_bearing
from warmup_project.sim.world import WorldError, load_world

WORLD_FRAME = 'world'
NS_PER_S = 1000000000
ODOM_PERIOD_S = 0.05            # odom, tf, bump, accel, encoders, ground truth: 20 Hz
SCAN_PERIOD_S = neato.SCAN_TIME_S
PRESS_BUMP_S = 0.2
SCAN_INTENSITY = 10.0
POSE_COVARIANCE = 0.1           # the driver's, on x, y and z
MAX_TICK_S = 0.05               # beyond this odometry would fall under 20 Hz
MAX_SPEED = 1000.0
MAX_CATCHUP_S = 0.5             # wall s of lag after which the clock stops trying to catch up
ABSURD_LINEAR_MPS = 10.0        # commands beyond these are refused, not scaled
ABSURD_ANGULAR_RADPS = 100.0
WARN_PERIOD_S = 2.0
NO_RETURN_VALUES = {'zero': 0.0, 'inf': math.inf}
WALL_HEIGHT_M = 0.4
NOSE_WIDTH_M = 0.03
PAUSE_POLL_WALL_S = 0.05        # how often a clock_stop pause checks for shutdown


class ParamError(ValueError):
    """A private parameter with a value the node cannot use."""


def _param(name, default, convert, valid, valid_text):
    raw = rospy.get_param('~' + name, default)
    try:
        value = convert(raw)
    except (TypeError, ValueError):
        raise ParamError('~%s: %r is not usable (want %s)' % (name, raw, valid_text))
    if not valid(value):
        raise ParamError('~%s: %r is out of range (want %s)' % (name, raw, valid_text))
    return value


def _to_bool(raw):
    if isinstance(raw, bool):
        return raw
    if isinstance(raw, str) and raw.lower() in ('true', 'false'):
        return raw.lower() == 'true'
    raise ValueError(raw)


def _to_int(raw):
    if isinstance(raw, bool) or float(raw) != int(float(raw)):
        raise ValueError(raw)
    return int(float(raw))


def read_params():
    """Every private parameter, checked; raises ParamError naming the bad one."""
    p = dict(
        world=_param('world', 'room', str, lambda v: bool(v), 'a world name or a YAML path'),
        speed=_param('speed', 1.0, float, lambda v: math.isfinite(v) and v <= MAX_SPEED,
                     'a finite real-time factor <= %g; <= 0 = as fast as possible' % MAX_SPEED),
        seed=_param('seed', 0, _to_int, lambda v: v >= 0, 'an integer >= 0'),
        noise=_param('noise', True, _to_bool, lambda v: True, 'true or false'),
        no_return=_param('no_return', 'zero', str, lambda v: v in NO_RETURN_VALUES,
                         "'zero' or 'inf'"),
        cmd_timeout_s=_param('cmd_timeout_s', 0.0, float, lambda v: math.isfinite(v) and v >= 0,
                             'seconds >= 0, 0 = no timeout'),
        tick_s=_param('tick_s', 0.01, float, lambda v: 0.0 < v <= MAX_TICK_S,
                      'seconds in (0, %g]' % MAX_TICK_S),
        clock_every=_param('clock_every', 1, _to_int, lambda v: v >= 1, 'an integer >= 1'),
        faults=_faults_param(),
    )
    odom_every = _every(ODOM_PERIOD_S, p['tick_s'])
    if odom_every % p['clock_every']:
        raise ParamError('~clock_every = %d: must divide the %d ticks between odometry messages'
                         % (p['clock_every'], odom_every))
    return p


def _every(period_s, tick_s):
    """Ticks between two messages of period_s (at least 1)."""
    return max(1, int(period_s / tick_s + 1e-9))


def _faults_param():
    raw = rospy.get_param('~faults', [])
    try:
        return sim_faults.faults_from_param(raw)
    except sim_faults.FaultError as err:
        raise ParamError('~faults: %s (want a list of {at_s >= 0, fault in %s, duration_s, arg})'
                         % (err, '|'.join(sorted(sim_faults.FAULTS))))


class NeatoSim(object):
    """The simulator node: build it after rospy.init_node, then call run()."""

    def __init__(self, params, world):
        self.p = params
        self.world = world
        self.tick_s = params['tick_s']
        self.tick_ns = int(round(self.tick_s * NS_PER_S))   # stamps from integers: no float drift
        # spawn(3)'s first two children are spawn(2)'s: adding the fault stream changes no run
        robot_seed, laser_seed, fault_seed = np.random.SeedSequence(params['seed']).spawn(3)
        self.robot = Robot(world, np.random.default_rng(robot_seed), noise=params['noise'])
        self.laser = Laser(np.random.default_rng(laser_seed), noise=params['noise'],
                           no_return=NO_RETURN_VALUES[params['no_return']])
        self.person = Person(world.person) if world.person is not None else None
        self.lock = threading.Lock()
        self.ticks = 0
        self.odom_every = _every(ODOM_PERIOD_S, self.tick_s)
        self.scan_every = _every(SCAN_PERIOD_S, self.tick_s)
        self.clock_every = params.get('clock_every', 1)
        self.wheels_cmd = (0.0, 0.0)
        self.last_cmd_s = 0.0
        self.world_to_odom = world.robot_start
        self.faults = sim_faults.FaultSchedule(params.get('faults', ()))
        self.fault_rng = np.random.default_rng(fault_seed)
        self.back_ticks = 0             # how far clock_back faults moved the published clock
        self.pause_wall_s = 0.0         # a clock_stop fault waiting to pause the loop

        self.clock_pub = rospy.Publisher('/clock', Clock, queue_size=10)
        self.odom_pub = rospy.Publisher('odom', Odometry, queue_size=10)
        self.truth_pub = rospy.Publisher('sim/ground_truth', Odometry, queue_size=10)
        self.scan_pub = rospy.Publisher('scan', LaserScan, queue_size=10)
        self.stable_pub = rospy.Publisher('stable_scan', LaserScan, queue_size=10)
        self.cloud_pub = rospy.Publisher('projected_stable_scan', PointCloud2, queue_size=10)
        self.bump_pub = rospy.Publisher('bump', Int8MultiArray, queue_size=10)
        self.accel_pub = rospy.Publisher('accel', Float32MultiArray, queue_size=10)
        self.encoders_pub = rospy.Publisher('encoders', Float32MultiArray, queue_size=10)
        self.world_pub = rospy.Publisher('sim/world', MarkerArray, queue_size=1, latch=True)
        self.person_pub = rospy.Publisher('sim/person', PoseStamped, queue_size=10)
        self.person_marker_pub = rospy.Publisher('sim/person_marker', Marker, queue_size=2)
        self.contact_pub = rospy.Publisher('sim/contact', Int8MultiArray, queue_size=10)
        self.faults_pub = rospy.Publisher('sim/faults', String, queue_size=10, latch=True)
        self.tf = tf2_ros.TransformBroadcaster()
        self.tf_static = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd_vel, queue_size=10)
        rospy.Subscriber('raw_vel', Float32MultiArray, self.on_raw_vel, queue_size=10)
        rospy.Subscriber('sim/fault', String, self.on_fault, queue_size=20)
        rospy.Service('reset_odom', Empty, self.on_reset_odom)
        rospy.Service('sim/reset', Empty, self.on_reset)
        rospy.Service('sim/press_bump', Trigger, self.on_press_bump)

        self.clock_msg = Clock()
        self.publish_static()
        self.world_pub.publish(self.world_markers())

    @property
    def now_s(self):
        return self.ticks * self.tick_s

    def stamp(self):
        """Published sim time now as a rospy.Time, exact to the nanosecond."""
        ns = (self.ticks - self.back_ticks) * self.tick_ns
        return rospy.Time(ns // NS_PER_S, ns % NS_PER_S)

    # --- commands and services (other threads) ------------------------------------------------

    def on_cmd_vel(self, msg):
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)) or abs(v) > ABSURD_LINEAR_MPS \
                or abs(w) > ABSURD_ANGULAR_RADPS:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'neato_sim: refused cmd_vel linear.x=%r '
                                   'angular.z=%r (want finite, |v| <= %g, |w| <= %g)'
                                   % (v, w, ABSURD_LINEAR_MPS, ABSURD_ANGULAR_RADPS))
            return
        self.set_wheels(*neato.wheel_speeds(v, w))

    def on_raw_vel(self, msg):
        if len(msg.data) != 2 or not all(math.isfinite(x) and abs(x) <= ABSURD_LINEAR_MPS
                                         for x in msg.data):
            rospy.logwarn_throttle(WARN_PERIOD_S, 'neato_sim: refused raw_vel %r (want 2 finite '
                                   'wheel speeds within +-%g m/s)'
                                   % (list(msg.data), ABSURD_LINEAR_MPS))
            return
        left, right = msg.data
        self.set_wheels(*neato.wheel_speeds(*neato.body_twist(left, right)))

    def set_wheels(self, left_mps, right_mps):
        with self.lock:
            self.wheels_cmd = (left_mps, right_mps)
            self.last_cmd_s = self.now_s

    def on_fault(self, msg):
        with self.lock:
            try:
                fault = self.faults.command(self.now_s, msg.data)
            except sim_faults.FaultError as err:
                rospy.logwarn('neato_sim: fault command %r refused: %s' % (msg.data, err))
                return
        if fault == sim_faults.CLEAR:
            rospy.loginfo('neato_sim: every fault cleared at %.2f s' % self.now_s)

    def on_reset_odom(self, _req):
        with self.lock:
            self.reset_odom_locked()
        self.publish_static()
        return EmptyResponse()

    def reset_odom_locked(self):
        self.robot.reset_odom()
        self.world_to_odom = self.robot.pose    # odom's origin is where the robot is now

    def set_odom_locked(self, odom_pose):
        """Move the odometry pose (a jump of the odometry frame); world -> odom follows."""
        self.robot.odom_pose = Pose2D(*odom_pose)
        self.world_to_odom = compose(self.robot.pose, inverse(self.robot.odom_pose))

    def on_reset(self, _req):
        with self.lock:
            self.robot.reset()
            self.wheels_cmd = (0.0, 0.0)
            if self.person is not None:
                self.person.reset()
            self.world_to_odom = self.world.robot_start
        self.publish_static()
        return EmptyResponse()

    def on_press_bump(self, _req):
        with self.lock:
            self.robot.press_front(PRESS_BUMP_S)
        return TriggerResponse(success=True, message='front switches closed for %.1f s'
                               % PRESS_BUMP_S)

    # --- the loop -------------------------------------------------------------------------

    def run(self):
        """Step the world until shutdown, sim time = wall time x ~speed (or flat out)."""
        speed = self.p['speed']
        wall_start, sim_start = time.monotonic(), self.now_s
        while not rospy.is_shutdown():
            if speed > 0.0:
                lag_s = (time.monotonic() - wall_start) - (self.now_s - sim_start) / speed
                if lag_s < 0.0:
                    time.sleep(-lag_s)
                    continue
                if lag_s > MAX_CATCHUP_S:       # cannot keep up: carry on from here, no burst
                    wall_start += lag_s
            self.step()
            if self.pause_wall_s > 0.0:         # clock_stop: nothing moves, no clock
                paused = self.pause(self.pause_wall_s)
                self.pause_wall_s = 0.0
                wall_start += paused

    def pause(self, wall_s):
        """Publish nothing for wall_s wall seconds (or until shutdown); the wall s paused."""
        start = time.monotonic()
        while not rospy.is_shutdown() and time.monotonic() - start < wall_s:
            time.sleep(min(PAUSE_POLL_WALL_S, max(0.0, wall_s - (time.monotonic() - start))))
        return time.monotonic() - start

    def step(self):
        """One tick: command, person, robot, then whatever messages are due."""
        restatic = False
        with self.lock:
            restatic = self.apply_fault_events(self.faults.update(self.now_s))
            timeout = self.p['cmd_timeout_s']
            if timeout > 0.0 and self.now_s - self.last_cmd_s > timeout:
                self.wheels_cmd = (0.0, 0.0)
            self.robot.command_wheels(*self.wheels_cmd)
            legs = None
            if self.person is not None:
                self.person.step(self.tick_s, self.robot.pose[:2], self.robot.radius_m)
                legs = self.person.legs()
            self.robot.step(self.tick_s, legs)
            self.ticks += 1
            stamp = self.stamp()
            if self.ticks % self.odom_every == 0:
                self.publish_odometry(stamp)
            if self.ticks % self.scan_every == 0:
                self.publish_scan(stamp, legs)
            if self.faults.changed:
                self.faults.changed = False
                self.faults_pub.publish(String(data=self.faults.describe()))
        if restatic:
            self.publish_static()
        if self.ticks % self.clock_every == 0:
            self.clock_msg.clock = stamp
            self.clock_pub.publish(self.clock_msg)

    def apply_fault_events(self, started):
        """The one-shot faults that started this tick; True if world -> odom changed."""
        restatic = False
        for f in started:
            rospy.loginfo('neato_sim: fault started at %.2f s: %s' % (self.now_s, f.describe()))
            if f.name == 'odom_reset':
                self.reset_odom_locked()
                restatic = True
            elif f.name == 'odom_jump':
                self.set_odom_locked(sim_faults.jumped_pose(self.robot.odom_pose, f.arg))
                restatic = True
            elif f.name == 'clock_back':
                self.back_ticks += sim_faults.clock_back_ticks(f, self.ticks - self.back_ticks,
                                                               self.tick_s)
            elif f.name == 'clock_stop':
                self.pause_wall_s = f.duration_s
        return restatic

    # --- outgoing messages: the one place where sensor data leaves the simulator ----------------

    def publish_odometry(self, stamp):
        r = self.robot
        (x, y, q), tf_ok = sim_faults.odom_message_fields(self.faults, self.now_s, r.odom_pose)
        odom = _odometry(stamp, neato.ODOM_FRAME, (x, y, r.odom_pose.yaw),
                         r.odom_twist_mps_radps, POSE_COVARIANCE)
        o = odom.pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        self.odom_pub.publish(odom)
        # a bad quaternion goes out on odom only: tf2 would refuse it (TF carries the pose)
        self.tf.sendTransform(_transform(stamp, neato.ODOM_FRAME, neato.BASE_FRAME,
                                         (x, y, r.odom_pose.yaw)))
        self.truth_pub.publish(_odometry(stamp, WORLD_FRAME, r.pose, r.twist_mps_radps, 0.0))
        self.contact_pub.publish(Int8MultiArray(data=_touching_switches(r.contacts)))
        bump = sim_faults.corrupt_bump(self.faults, self.now_s, r.bump)
        self.bump_pub.publish(Int8MultiArray(data=[int(s) for s in bump]))
        self.accel_pub.publish(Float32MultiArray(data=list(r.accel_g)))
        self.encoders_pub.publish(Float32MultiArray(data=list(r.encoders_m)))
        if self.person is not None:
            msg = PoseStamped()
            msg.header.stamp, msg.header.frame_id = stamp, WORLD_FRAME
            msg.pose.position.x, msg.pose.position.y = self.person.x, self.person.y
            _set_quaternion(msg.pose.orientation, self.person.heading_rad)
            self.person_pub.publish(msg)

    def publish_scan(self, stamp, legs):
        true_ranges = self.laser.scan(self.world, self.robot.pose, legs)
        out = sim_faults.corrupt_scan(self.faults, true_ranges, neato.SCAN_ANGLE_MIN_RAD,
                                      neato.SCAN_INCREMENT_RAD, neato.LASER_FRAME,
                                      self.laser.no_return, self.fault_rng)
        if out is not None:         # None: laser_frozen, nothing goes out
            scan = LaserScan()
            scan.header.stamp, scan.header.frame_id = stamp, out.frame_id
            scan.angle_min, scan.angle_max = out.angle_min, out.angle_max
            scan.angle_increment = out.angle_increment
            scan.scan_time = neato.SCAN_TIME_S
            scan.range_min, scan.range_max = neato.SCAN_RANGE_MIN_M, neato.SCAN_RANGE_MAX_M
            scan.ranges = out.ranges.tolist()
            scan.intensities = [SCAN_INTENSITY] * len(scan.ranges)
            self.scan_pub.publish(scan)
            self.stable_pub.publish(scan)
            self.cloud_pub.publish(self.projected(stamp, out))
        if self.person is not None:
            self.person_marker_pub.publish(self.person_marker(stamp, legs))

    def projected(self, stamp, out):
        """The scan's returns (a faults.ScanOut) as a PointCloud2 in odom, through odometry."""
        points = neato.scan_to_points(out.ranges, out.angle_min, out.angle_increment)
        o = self.robot.odom_pose
        c, s = math.cos(o.yaw), math.sin(o.yaw)
        xyz = np.zeros((len(points), 3), dtype=np.float32)
        xyz[:, 0] = o.x + c * points.xy[:, 0] - s * points.xy[:, 1]
        xyz[:, 1] = o.y + s * points.xy[:, 0] + c * points.xy[:, 1]
        xyz[:, 2] = neato.LASER_Z_M
        cloud = PointCloud2()
        cloud.header.stamp, cloud.header.frame_id = stamp, neato.ODOM_FRAME
        cloud.height, cloud.width = 1, len(xyz)
        cloud.fields = [PointField(name=n, offset=4 * i, datatype=PointField.FLOAT32, count=1)
                        for i, n in enumerate('xyz')]
        cloud.is_bigendian, cloud.is_dense = False, True
        cloud.point_step, cloud.row_step = 12, 12 * len(xyz)
        cloud.data = xyz.tobytes()
        return cloud

    def publish_static(self):
        """base_link -> base_laser_link and world -> odom, together (tf_static keeps one message)."""
        stamp = self.stamp()
        laser = _transform(stamp, neato.BASE_FRAME, neato.LASER_FRAME, neato.LASER_POSE)
        laser.transform.translation.z = neato.LASER_Z_M
        self.tf_static.sendTransform([laser, _transform(stamp, WORLD_FRAME, neato.ODOM_FRAME,
                                                        self.world_to_odom)])

    # --- markers ---------------------------------------------------------------------------------

    def world_markers(self):
        segments = [((x1, y1), (x2, y2)) for x1, y1, x2, y2 in self.world.segments]
        out = []
        if segments:
            out.append(markers.line_list('walls', 0, WORLD_FRAME, segments, color='grey'))
        out += [markers.cylinder('obstacles', i, WORLD_FRAME, (x, y), r, height_m=WALL_HEIGHT_M,
                                 color='orange')
                for i, (x, y, r) in enumerate(self.world.obstacles)]
        body = markers.cylinder('robot', 0, neato.BASE_FRAME, (0.0, 0.0), neato.ROBOT_RADIUS_M,
                                height_m=neato.LASER_Z_M, color='blue')
        nose = markers.arrow('robot', 1, neato.BASE_FRAME, (0.0, 0.0),
                             (neato.ROBOT_RADIUS_M, 0.0), color='white')
        nose.scale.x = nose.scale.y = nose.scale.z = NOSE_WIDTH_M
        nose.pose.position.z = neato.LASER_Z_M      # on top of the body
        for m in (body, nose):
            m.frame_locked = True                   # drawn where the robot is in TF
        return markers.array(out + [body, nose])

    def person_marker(self, stamp, legs):
        return markers.points('person', 0, WORLD_FRAME, [(x, y) for x, y, _ in legs],
                              color='green', size_m=2.0 * self.person.config.leg_radius_m,
                              stamp=stamp)


def _touching_switches(contact_bearings):
    """[leftFront, leftSide, rightFront, rightSide] closed by the body touching something (no
    injected fault, no sim/press_bump tap)."""
    closed = [0, 0, 0, 0]
    for bearing in contact_bearings:
        for i, s in enumerate(switches_for_bearing(bearing)):
            closed[i] = closed[i] or int(s)
    return closed


def _set_quaternion(q, yaw_rad):
    q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw_rad)


def _odometry(stamp, frame, pose, twist, covariance):
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = stamp, frame
    msg.child_frame_id = neato.BASE_FRAME
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose[0], pose[1]
    _set_quaternion(msg.pose.pose.orientation, pose[2])
    if covariance:
        cov = [0.0] * 36
        cov[0] = cov[7] = cov[14] = covariance
        msg.pose.covariance = cov
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = twist
    return msg


def _transform(stamp, parent, child, pose):
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y = pose[0], pose[1]
    _set_quaternion(t.transform.rotation, pose[2])
    return t


def main():
    rospy.init_node('neato_sim')
    try:
        params = read_params()
    except ParamError as err:
        rospy.logfatal('neato_sim: %s' % err)
        sys.exit(2)
    try:
        world = load_world(params['world'])
    except WorldError as err:
        rospy.logfatal('neato_sim: ~world = %r is not usable: %s' % (params['world'], err))
        sys.exit(2)
    sim = NeatoSim(params, world)
    rospy.loginfo('neato_sim: world %s (%s), speed %g, seed %d, noise %s, no_return %s, '
                  'tick %g s, /clock every %d' % (
                      world.name, world.source, params['speed'], params['seed'], params['noise'],
                      params['no_return'], params['tick_s'], params['clock_every']))
    sim.run()
