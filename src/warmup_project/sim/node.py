"""neato_sim: the ROS face of the simulator, speaking like the Neato's Noetic driver.

All the physics lives in robot.py, odometry.py, person.py and laser.py (the world's
geometry in ../world_geometry.py), and the messages are built by core.py's SimCore (which
the evaluator's lockstep runner uses without ROS); this node only reads parameters
(node_params.py), paces the clock, publishes and answers services.

Parameters (private, read once at start; a bad one is fatal, named in the log; the table
with every valid range: sim/node_params.py):
  ~world          'room'   a name from the package's worlds/ or a path to a YAML world
  ~speed          1.0      real-time factor; 0 or negative = as fast as possible
  ~seed           0        seed of every random draw (laser noise, dropouts, odometry)
  ~noise          true     false: exact ranges, every beam in range returns, exact odometry
  ~profile        'neato'  what to imitate: 'neato' (the real robot and its Noetic driver) or
                           'gazebo' (the course's Gazebo Neato: inf for no return, a return on
                           every beam that hits, 10 mm noise, frames laser_link and
                           base_footprint, no speed cap, any contact presses all four switches)
  ~no_return      ''       what a missing beam reads: 'zero' (0.0, the robot), 'inf' (Gazebo);
                           '' the profile's
  ~cmd_timeout_s  0.0      stop when no command came for this long (sim s); 0 = never (the driver)
  ~tick_s         0.01     simulation step, sim s, in (0, 0.05]
  ~clock_every    1        publish /clock every this many ticks (it must divide the ticks
                           between odometry messages, so that every message goes out with
                           a clock that covers its stamp). Every node on sim time takes
                           each /clock message, and rospy carries only a few thousand a
                           second: fewer of them let fast runs go faster
  ~dropouts       ''       how missing beams fall: 'per_scan' (afresh each scan, in runs like
                           the recordings'; the neato profile's default here), 'surface' (on
                           dark stretches of the surfaces, so they persist as on the robot; a
                           wall may stay dark for seconds, which the behaviours do not cope
                           with yet), 'none'; '' the profile's
  ~odom_start     [0,0,0]  the odometry pose [x, y, yaw] at the start (and after sim/reset), as
                           on a robot that has driven before the node starts
  ~stale_repeat   0.0      the share of a still robot's readings repeated from the last scan, as
                           the 2017 driver did (0.66 in the recordings); 0 = the Noetic driver
  ~link_delay_s   0.0      the Wi-Fi link: scans, odometry, TF, bump, accel, encoders and the
                           commands arrive this late (sim s)
  ~link_loss      0.0      and this share of them is lost, in bursts of 3 on average (so 0.75
                           at most; sim/link.py); ground truth is never delayed or lost
  ~scan_latency_s 0.0      a scan goes out this long after its sweep (sim s; the recordings:
                           0.2 to 0.4): scan stamped as it goes out, as the driver does,
                           stable_scan with the sweep's time (the odometry's at the sweep)
  ~sensor_period_s 0.05    odom, tf, bump, accel and encoders go out this often (sim s; the
                           2017 driver's 20 Hz; 2018 and the Noetic driver: 0.15 to 0.2)
  ~pace_lag_s     0.0      hold the clock for a late driver: once commands are coming, when the
                           latest is older than this (sim s), wait up to ~pace_wait_s wall s
                           for the next one (after such a timeout, run free until a command
                           comes). 0 = never: a real robot does not wait. The rostests set it
                           (0.25, above a 10 Hz loop's period), so that a loaded machine slows
                           a fast run down instead of changing what the controller sees
  ~pace_wait_s    0.5      the longest such wait, wall s
  ~faults         []       faults on a schedule: a list of {at_s, fault, duration_s, arg}
                           (sim/faults.py lists the faults, their defaults and what each does)

Subscribed (relative names, so remappable):
  cmd_vel  geometry_msgs/Twist           the driver's arithmetic (neato.wheel_speeds: any finite
                                         command, scaled down together past the wheels' limit);
                                         kept until the next command (a zero Twist stops); NaN
                                         and inf are refused with a throttled warning
  raw_vel  std_msgs/Float32MultiArray    [left, right] wheel speeds, m/s, scaled down together
                                         to the wheels' 0.3 m/s like cmd_vel
  /clicked_point  geometry_msgs/PointStamped  rviz's Publish Point tool: a click on the robot
                                         (world, odom or base_link) presses the bumper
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
                         already matches the odometry). As the Neato's driver, a scan with no
                         return that repeats the one before is not sent (open space, a blind
                         laser: one empty scan, then none until there is a return; the gazebo
                         profile sends every scan)
  projected_stable_scan  sensor_msgs/PointCloud2  the scan's returns as x, y, z float32 in odom
  bump                   std_msgs/Int8MultiArray  [leftFront, leftSide, rightFront, rightSide]
  accel                  std_msgs/Float32MultiArray [x, y, z] g;  encoders: [left, right] m
  sim/ground_truth       nav_msgs/Odometry    world -> base_link, true twist in base_link, with odom
  sim/person             geometry_msgs/PoseStamped  the person's centre in world (if any), with odom
  sim/world              visualization_msgs/MarkerArray  latched: walls, obstacles, the robot body
  sim/person_marker      visualization_msgs/Marker  the legs, with each scan
  sim/contact            std_msgs/Int8MultiArray  where the body touches something: [leftFront,
                         leftSide, rightFront, rightSide, rear] (no injected fault, no
                         sim/press_bump tap; the rear, where the Neato has no switch,
                         included), with odom: what a test judges real contacts by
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
import logging
import os
import signal
import sys
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan, PointCloud2
from std_msgs.msg import Float32MultiArray, Int8MultiArray, String
from std_srvs.srv import Empty, EmptyResponse, Trigger, TriggerResponse
from visualization_msgs.msg import Marker, MarkerArray

from warmup_project import ros_node
from warmup_project.sim import faults as sim_faults
from warmup_project.sim.core import SimCore
from warmup_project.sim.node_params import sim_params
from warmup_project.world import WorldError, load_world

MAX_CATCHUP_S = 0.5             # wall s of lag after which the clock stops trying to catch up
WARN_PERIOD_S = 2.0
PAUSE_POLL_WALL_S = 0.05        # how often a clock_stop pause checks for shutdown
PACE_LOG_PERIOD_S = 10.0        # wall s between the notes on how long a late driver was waited for
QUEUE_SIZE = 10
# every topic SimCore.step() returns, with its type (tf goes through the broadcaster)
TOPICS = (
    ('odom', Odometry), ('sim/ground_truth', Odometry), ('scan', LaserScan),
    ('stable_scan', LaserScan), ('projected_stable_scan', PointCloud2),
    ('bump', Int8MultiArray), ('accel', Float32MultiArray), ('encoders', Float32MultiArray),
    ('sim/person', PoseStamped), ('sim/person_marker', Marker), ('sim/contact', Int8MultiArray),
)


def _log(level, text):
    (rospy.logwarn if level == 'warn' else rospy.loginfo)(text)


class NeatoSim(object):
    """The simulator node: build it after rospy.init_node, then call run().

    The core (SimCore) is touched only under self.lock: the loop steps it, the command and
    service callbacks (other threads) change it. Messages go out after the lock is let go.
    """

    def __init__(self, params, world):
        self.p = params
        self.world = world
        self.core = SimCore(params, world, log=_log)
        self.lock = threading.Lock()
        self.clock_every = params['clock_every']
        self.stopping = False           # set by SIGINT/SIGTERM; the loop ends at its next tick
        # ~pace_lag_s: the sim time of the latest command (None before the first), whether the
        # last wait for one timed out (then no waiting until a command comes), and the total
        self.pace_lag_s = params['pace_lag_s']
        self.pace_wait_s = params['pace_wait_s']
        self.cmd_sim_s = None
        self.pace_off = False
        self.cmd_came = threading.Event()
        self.held_wall_s = 0.0
        self.held_logged_wall = time.monotonic()

        self.clock_pub = rospy.Publisher('/clock', Clock, queue_size=QUEUE_SIZE)
        self.pubs = {topic: rospy.Publisher(topic, msg_type, queue_size=QUEUE_SIZE)
                     for topic, msg_type in TOPICS}
        self.world_pub = rospy.Publisher('sim/world', MarkerArray, queue_size=1, latch=True)
        self.faults_pub = rospy.Publisher('sim/faults', String, queue_size=QUEUE_SIZE, latch=True)
        self.pubs['sim/faults'] = self.faults_pub
        self.tf = tf2_ros.TransformBroadcaster()
        self.tf_static = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber('cmd_vel', Twist, self.on_cmd_vel, queue_size=QUEUE_SIZE)
        rospy.Subscriber('raw_vel', Float32MultiArray, self.on_raw_vel, queue_size=QUEUE_SIZE)
        rospy.Subscriber('sim/fault', String, self.on_fault, queue_size=20)
        rospy.Subscriber('/clicked_point', PointStamped, self.on_clicked_point, queue_size=2)
        rospy.Service('reset_odom', Empty, self.on_reset_odom)
        rospy.Service('sim/reset', Empty, self.on_reset)
        rospy.Service('sim/press_bump', Trigger, self.on_press_bump)

        self.clock_msg = Clock()
        self.publish_static()
        self.world_pub.publish(self.core.world_markers())

    # the physics, for tests and tools that hold a node
    @property
    def robot(self):
        return self.core.robot

    @property
    def now_s(self):
        return self.core.now_s

    # --- commands and services (other threads) ------------------------------------------------

    def command_came(self):
        """Under self.lock: a driver is commanding (for ~pace_lag_s)."""
        self.cmd_sim_s = self.core.now_s
        self.pace_off = False
        self.cmd_came.set()

    def on_cmd_vel(self, msg):
        with self.lock:
            why = self.core.cmd_vel(msg.linear.x, msg.angular.z)
            self.command_came()
        if why:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'neato_sim: ' + why)

    def on_raw_vel(self, msg):
        with self.lock:
            why = self.core.raw_vel(msg.data)
            self.command_came()
        if why:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'neato_sim: ' + why)

    def on_fault(self, msg):
        try:
            with self.lock:
                self.core.fault_command(msg.data)
        except sim_faults.FaultError as err:
            rospy.logwarn('neato_sim: fault command %r refused: %s' % (msg.data, err))

    def on_clicked_point(self, msg):
        with self.lock:
            what = self.core.press_bump_at(msg.header.frame_id, msg.point.x, msg.point.y)
        rospy.loginfo('neato_sim: ' + what)

    def on_reset_odom(self, _req):
        with self.lock:
            self.core.reset_odom()
        self.publish_static()
        return EmptyResponse()

    def on_reset(self, _req):
        with self.lock:
            self.core.reset()
        self.publish_static()
        return EmptyResponse()

    def on_press_bump(self, _req):
        with self.lock:
            message = self.core.press_bump()
        return TriggerResponse(success=True, message=message)

    # --- the loop -------------------------------------------------------------------------

    def stop(self, _signum=None, _frame=None):
        """The SIGINT/SIGTERM handler: only a flag. Shutting rospy down from inside a signal
        handler could interrupt this thread in the middle of a publish, holding the topic's
        lock that shutdown then waits for (the node hung on exit); the loop does it instead,
        between ticks."""
        self.stopping = True

    def running(self):
        return not (self.stopping or rospy.is_shutdown())

    def run(self):
        """Step the world until shutdown, sim time = wall time x ~speed (or flat out)."""
        speed = self.p['speed']
        wall_start, sim_start = time.monotonic(), self.core.now_s
        while self.running():
            wall_start += self.wait_for_driver()
            if speed > 0.0:
                lag_s = (time.monotonic() - wall_start) - (self.core.now_s - sim_start) / speed
                if lag_s < 0.0:
                    time.sleep(-lag_s)
                    continue
                if lag_s > MAX_CATCHUP_S:       # cannot keep up: carry on from here, no burst
                    wall_start += lag_s
            self.step()
            if self.core.pause_wall_s > 0.0:    # clock_stop: nothing moves, no clock
                paused = self.pause(self.core.pause_wall_s)
                self.core.pause_wall_s = 0.0
                wall_start += paused

    def driver_late(self):
        with self.lock:
            return (self.cmd_sim_s is not None and not self.pace_off
                    and self.core.now_s - self.cmd_sim_s > self.pace_lag_s)

    def wait_for_driver(self):
        """~pace_lag_s: while the commanding driver is late, hold the clock (up to
        ~pace_wait_s wall s, then run free until it commands again); the wall s held."""
        if self.pace_lag_s <= 0.0 or not self.driver_late():
            return 0.0
        start = time.monotonic()
        self.cmd_came.clear()
        while self.running() and self.driver_late():
            left_s = self.pace_wait_s - (time.monotonic() - start)
            if left_s <= 0.0:
                with self.lock:
                    self.pace_off = True
                break
            self.cmd_came.wait(min(left_s, PAUSE_POLL_WALL_S))
            self.cmd_came.clear()
        now = time.monotonic()
        self.held_wall_s += now - start
        if now - self.held_logged_wall > PACE_LOG_PERIOD_S:
            self.held_logged_wall = now
            rospy.loginfo('neato_sim: held the clock %.1f wall s in all for a late driver '
                          '(~pace_lag_s %g)' % (self.held_wall_s, self.pace_lag_s))
        return now - start

    def pause(self, wall_s):
        """Publish nothing for wall_s wall seconds (or until shutdown); the wall s paused."""
        start = time.monotonic()
        while self.running() and time.monotonic() - start < wall_s:
            time.sleep(min(PAUSE_POLL_WALL_S, max(0.0, wall_s - (time.monotonic() - start))))
        return time.monotonic() - start

    def step(self):
        """One tick of the core, then its messages, the static transforms if they moved, and
        the clock."""
        with self.lock:
            out = self.core.step()
            restatic = self.core.statics_changed
            stamp, ticks = self.core.stamp(), self.core.ticks
        for topic, msg in out:
            if topic == 'tf':
                self.tf.sendTransform(msg)
            else:
                self.pubs[topic].publish(msg)
        if restatic:
            self.publish_static()
        if ticks % self.clock_every == 0:
            self.clock_msg.clock = stamp
            self.clock_pub.publish(self.clock_msg)

    def publish_static(self):
        """base_link -> base_laser_link and world -> odom, together (tf_static keeps one message)."""
        with self.lock:
            transforms = self.core.static_transforms()
        self.tf_static.sendTransform(transforms)


def build():
    """Read the params, load the world, build the node; returns its loop (for run_node)."""
    params = sim_params(rospy.get_param)
    try:
        world = load_world(params['world'])
    except WorldError as err:
        raise WorldError('~world = %r is not usable: %s' % (params['world'], err))
    sim = NeatoSim(params, world)
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, sim.stop)
    rospy.loginfo('neato_sim: world %s (%s), profile %s, speed %g, seed %d, noise %s, '
                  'no_return %s, dropouts %s, tick %g s, /clock every %d' % (
                      world.name, world.source, params['profile'], params['speed'],
                      params['seed'], params['noise'], params['no_return'] or "the profile's",
                      params['dropouts'] or "the profile's", params['tick_s'],
                      params['clock_every']))
    return lambda: _run_and_exit(sim)


def _run_and_exit(sim):
    try:
        sim.run()
    finally:
        rospy.signal_shutdown('neato_sim stopped')
    # rospy is shut down and unregistered; the interpreter's own teardown (numpy, rospy's
    # modules and threads) would add 0.15-0.2 s to every SIGINT for nothing: flush and go
    logging.shutdown()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def main():
    # rospy's own signal handlers would shut it down from inside whatever the loop is doing;
    # NeatoSim.stop only raises a flag, and the loop shuts rospy down between ticks
    ros_node.run_node('neato_sim', build, disable_signals=True)
