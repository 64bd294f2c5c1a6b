"""The simulator's clock and messages, without the transport: the heart of neato_sim.

SimCore owns the world, the robot, the laser, the person (and the world's other walkers,
whom the laser sees and the robot bumps like the person: distractors) and the fault
schedule. Each step() advances one tick and returns the messages due then as (topic,
message) pairs, the same message objects the node publishes (built with genpy's Time, no
rospy). The node (sim/node.py) publishes them and paces the ticks on the wall clock; the
evaluator's lockstep runner (evaluate/lockstep.py) hands them straight to controllers'
callbacks. What one does, the other does, to the message.

Topics of step() (relative, as the node publishes them): odom, tf (a TransformStamped),
sim/ground_truth, sim/contact ([leftFront, leftSide, rightFront, rightSide, rear]: where the
body touches something, rear included), bump, accel, encoders, sim/person (with odometry,
20 Hz);
scan, stable_scan, projected_stable_scan, sim/person_marker (with each scan, 5 Hz);
sim/faults (on a change). `wanted`, a set of topic names, limits what is built (a
PointCloud2 or a marker nobody reads costs time); None builds everything.
tf_static (static_transforms()) is the node's to send when `statics_changed` is set.

Commands: cmd_vel(v, w) and raw_vel(left, right) take any finite command and turn it into
wheel speeds as the driver does (scaled down together past the wheels' limit); non-finite
ones are refused. Each returns None or why it refused, for the caller to log.
"""
import copy
import math
from collections import namedtuple

import genpy
import numpy as np
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float32MultiArray, Header, Int8MultiArray, String

from warmup_project import markers, neato
from warmup_project.geometry import (Pose2D, compose, inverse, quaternion_from_yaw, to_parent,
                                     to_parent_array)
from warmup_project.sim import faults as sim_faults
from warmup_project.sim import profiles
from warmup_project.sim.link import Link
from warmup_project.sim.person import Person
from warmup_project.sim.robot import contact_sectors

WORLD_FRAME = 'world'
NS_PER_S = 1000000000
OTHER_KEEP_M = 0.4              # the world's other walkers stop this short of the robot and
                                # of the person (sim/person.py; the marker shows the person)
ODOM_PERIOD_S = 0.05            # ground truth, and by default odom, tf, bump, accel and
                                # encoders: 20 Hz
SCAN_PERIOD_S = neato.SCAN_TIME_S
PRESS_BUMP_S = 0.2
CLICK_REACH_M = 0.15            # a click this near the body counts as on it
SCAN_INTENSITY = 10.0
POSE_COVARIANCE = 0.1           # the driver's, on x, y and z
NO_RETURN_VALUES = {'zero': 0.0, 'inf': math.inf}
WALL_HEIGHT_M = 0.4
NOSE_WIDTH_M = 0.03

Defaults = namedtuple('Defaults', 'seed noise no_return cmd_timeout_s tick_s faults dropouts '
                                   'profile odom_start stale_repeat link_delay_s link_loss '
                                   'scan_latency_s sensor_period_s')
# profile: 'neato' (the real robot) or 'gazebo' (the course's Gazebo Neato), sim/profiles.py.
# no_return and dropouts None: the profile's (sim/profiles.py; the neato profile's dropouts
# are 'per_scan': missing beams drawn afresh each scan in runs like the recordings'; 'surface'
# (sim/laser.py): they belong to stretches of the surfaces and persist, as on the robot, but
# a whole wall may stay dark, which the wall follower and the obstacle avoider do not cope
# with yet).
# odom_start: the odometry pose (x, y, yaw) at the start, as on a robot that has driven
# before the node starts. stale_repeat: the share of a still robot's readings the 2017
# driver repeated (0: the Noetic driver). link_delay_s, link_loss: the Wi-Fi link between the
# robot and the controllers (sim/link.py): what goes over it both ways (LINK_TOPICS, and the
# commands) arrives this late, and this share of it is lost, in bursts. scan_latency_s: how
# long after its sweep a scan comes out of the driver (the recordings: 0.2 s in 2017, 0.3 to
# 0.4 s in 2018; 0, the default: at once): both topics go out that late, `scan` stamped on
# its way out as the driver stamps it, `stable_scan` (and its projection) with the sweep's
# time, the odometry's at the sweep, as the Noetic driver stamps it. sensor_period_s: how often
# odom, tf, bump, accel and encoders go out (ODOM_PERIOD_S, 20 Hz, the 2017 driver's; the 2018
# recordings and the Noetic driver: about 0.15 to 0.2 s); ground truth stays at ODOM_PERIOD_S.
DEFAULTS = Defaults(seed=0, noise=True, no_return=None, cmd_timeout_s=0.0, tick_s=0.01,
                    faults=(), dropouts=None, profile=profiles.DEFAULT_PROFILE,
                    odom_start=(0.0, 0.0, 0.0), stale_repeat=0.0, link_delay_s=0.0,
                    link_loss=0.0, scan_latency_s=0.0, sensor_period_s=ODOM_PERIOD_S)
LINK_TOPICS = frozenset(('odom', 'tf', 'scan', 'stable_scan', 'projected_stable_scan', 'bump',
                         'accel', 'encoders'))
SCAN_TOPICS = frozenset(('scan', 'stable_scan', 'projected_stable_scan'))
SENSOR_TOPICS = frozenset(('odom', 'tf', 'bump', 'accel', 'encoders'))   # at sensor_period_s


def every(period_s, tick_s):
    """Ticks between two messages of period_s (at least 1)."""
    return max(1, int(period_s / tick_s + 1e-9))


def latency_ticks(latency_s, tick_s):
    """Ticks a message of latency_s waits (0: none)."""
    return int(round(latency_s / tick_s))


class SimCore(object):
    """One simulated Neato in a world. params: a dict with DEFAULTS' keys (missing ones
    take the default); world: a world_geometry.World; log(level, text): 'info' or 'warn'."""

    def __init__(self, params, world, log=None):
        p = DEFAULTS._asdict()
        p.update({k: v for k, v in params.items() if k in p})
        self.p = p
        self.world = world
        self.log = log or (lambda level, text: None)
        self.tick_s = p['tick_s']
        self.tick_ns = int(round(self.tick_s * NS_PER_S))   # stamps from integers: no float drift
        # spawn(3)'s first two children are spawn(2)'s: adding the fault stream changes no run
        # spawn(5)'s first three children are spawn(3)'s: adding the link changes no run
        robot_seed, laser_seed, fault_seed, up_seed, down_seed = \
            np.random.SeedSequence(p['seed']).spawn(5)
        self.uplink = Link(np.random.default_rng(up_seed))        # robot -> controllers
        self.downlink = Link(np.random.default_rng(down_seed))    # controllers -> robot
        self.profile = profiles.profile(p['profile'])
        laser_overrides = {'stale_repeat': p['stale_repeat']}
        if p['no_return'] is not None:
            laser_overrides['no_return'] = NO_RETURN_VALUES[p['no_return']]
        if p['dropouts'] is not None:
            laser_overrides['dropouts'] = p['dropouts']
        self.robot = profiles.make_robot(self.profile, world, np.random.default_rng(robot_seed),
                                         noise=p['noise'])
        self.laser = profiles.make_laser(self.profile, np.random.default_rng(laser_seed),
                                         noise=p['noise'], **laser_overrides)
        self.laser_frame = self.profile.laser_frame
        self.odom_child_frame = self.profile.odom_child_frame
        self.odom_start = Pose2D(*p['odom_start'])
        self.person = Person(world.person) if world.person is not None else None
        self.others = [Person(config, OTHER_KEEP_M) for config in world.others]
        self.ticks = 0
        self.odom_every = every(ODOM_PERIOD_S, self.tick_s)
        self.sensor_every = every(p['sensor_period_s'], self.tick_s)
        self.scan_every = every(SCAN_PERIOD_S, self.tick_s)
        self.scan_latency_ticks = latency_ticks(p['scan_latency_s'], self.tick_s)
        self.late_scans = []            # [(tick due, topic, message)] on their way out
        self.last_empty_scan = None     # the shape of the last scan, if it had no return
        self.wheels_cmd = (0.0, 0.0)
        self.last_cmd_s = 0.0
        self.world_to_odom = world.robot_start
        self.faults = sim_faults.FaultSchedule(p['faults'])
        self.fault_rng = np.random.default_rng(fault_seed)
        self.back_ticks = 0             # how far clock_back faults moved the published clock
        self.pause_wall_s = 0.0         # a clock_stop fault waiting to pause the loop
        self.statics_changed = True     # tf_static is due (world -> odom moved)
        self.legs = None
        self.tap_armed = None           # the tap waypoint the person waits at (-1: done)
        self.set_odom(self.odom_start)

    @property
    def now_s(self):
        return self.ticks * self.tick_s

    def stamp(self):
        """Published sim time now, exact to the nanosecond."""
        ns = (self.ticks - self.back_ticks) * self.tick_ns
        return genpy.Time(ns // NS_PER_S, ns % NS_PER_S)

    def published_s(self):
        """Published sim time now, s (behind now_s after a clock_back fault)."""
        return (self.ticks - self.back_ticks) * self.tick_s

    # --- commands and services -----------------------------------------------------------

    def cmd_vel(self, linear_mps, angular_radps):
        if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
            return ('refused cmd_vel linear.x=%r angular.z=%r (want finite values)'
                    % (linear_mps, angular_radps))
        self.set_wheels(*profiles.wheel_speeds(self.profile, linear_mps, angular_radps))
        return None

    def raw_vel(self, wheels):
        if len(wheels) != 2 or not all(math.isfinite(x) for x in wheels):
            return 'refused raw_vel %r (want 2 finite wheel speeds, m/s)' % (list(wheels),)
        self.set_wheels(*profiles.wheel_speeds(self.profile, *neato.body_twist(*wheels)))
        return None

    def set_wheels(self, left_mps, right_mps):
        if not self.downlink.perfect:
            self.downlink.send(self.now_s, (left_mps, right_mps))     # applied when it arrives
            return
        self.wheels_cmd = (left_mps, right_mps)
        self.last_cmd_s = self.now_s

    def update_link(self):
        """The link's delay and loss now: the params', or a link_bad fault's."""
        fault = self.faults.active('link_bad')
        if fault is not None:
            delay, loss = fault.arg, sim_faults.LINK_FAULT_LOSS
        else:
            delay, loss = self.p['link_delay_s'], self.p['link_loss']
        for link in (self.uplink, self.downlink):
            if (link.delay_s, link.loss) != (delay, loss):
                link.set(delay, loss)
        for wheels in self.downlink.due(self.now_s):
            self.wheels_cmd = wheels
            self.last_cmd_s = self.now_s

    def fault_command(self, text):
        """A sim/fault command; raises sim_faults.FaultError for one it cannot read."""
        fault = self.faults.command(self.now_s, text)
        if fault == sim_faults.CLEAR:
            self.log('info', 'neato_sim: every fault cleared at %.2f s' % self.now_s)

    def reset_odom(self):
        self.robot.reset_odom()
        self.world_to_odom = self.robot.pose    # odom's origin is where the robot is now
        self.statics_changed = True

    def set_odom(self, odom_pose):
        """Move the odometry pose (a jump of the odometry frame); world -> odom follows."""
        self.robot.odom_pose = Pose2D(*odom_pose)
        self.world_to_odom = compose(self.robot.pose, inverse(self.robot.odom_pose))
        self.statics_changed = True

    def reset(self):
        self.robot.reset()
        self.late_scans = []
        self.last_empty_scan = None     # the held-back scans' original may not have gone out
        self.wheels_cmd = (0.0, 0.0)
        for walker in ([self.person] if self.person is not None else []) + self.others:
            walker.reset()
        self.tap_armed = None
        self.set_odom(self.odom_start)

    def press_bump(self):
        # held past one sensor period at least, so that a bump message shows it (at a
        # sensor_period_s of 0.2 s or more, a 0.2 s press could fall between two)
        held_s = max(PRESS_BUMP_S, (self.sensor_every + 1) * self.tick_s)
        self.robot.press_front(held_s)
        return 'front switches closed for %.2f s' % held_s

    def press_bump_at(self, frame_id, x, y):
        """A point clicked in rviz (its Publish Point tool): on the robot's body (within
        CLICK_REACH_M of it), the bumper is pressed. Returns what happened, for the log."""
        if frame_id.lstrip('/') == WORLD_FRAME:
            point = (x, y)
        elif frame_id.lstrip('/') == neato.ODOM_FRAME:
            point = to_parent(self.world_to_odom, (x, y))
        elif frame_id.lstrip('/') == neato.BASE_FRAME:
            point = to_parent(self.robot.pose, (x, y))
        else:
            return 'clicked point in frame %r ignored (want %s, %s or %s)' % (
                frame_id, WORLD_FRAME, neato.ODOM_FRAME, neato.BASE_FRAME)
        gap = math.hypot(point[0] - self.robot.pose.x, point[1] - self.robot.pose.y) - \
            self.robot.radius_m
        if gap > CLICK_REACH_M:
            return 'clicked point %.2f m off the robot: not a press' % gap
        return 'clicked on the robot: ' + self.press_bump()

    def person_taps(self):
        """The demo's story: while the person pauses at one of the world's tap waypoints, the
        first moment the robot is within reach, the person taps its bumper (once a visit)."""
        person = self.person
        if not person.config.taps:
            return
        if not person.waiting:
            self.tap_armed = None
            return
        arrived = (person.target if person.finished else person.target - 1) % len(
            person.config.path)
        if self.tap_armed is None:
            self.tap_armed = arrived if arrived in person.config.taps else -1
        if self.tap_armed < 0:
            return
        reach = math.hypot(person.x - self.robot.pose.x, person.y - self.robot.pose.y)
        if reach <= person.config.tap_reach_m:
            self.tap_armed = -1
            self.log('info', 'neato_sim: the person taps the bumper at %.1f s' % self.now_s)
            self.press_bump()

    # --- one tick --------------------------------------------------------------------------

    def step(self, wanted=None):
        """One tick: command, person, robot; returns the (topic, message) pairs now due."""
        self.apply_fault_events(self.faults.update(self.now_s))
        self.update_link()
        timeout = self.p['cmd_timeout_s']
        if timeout > 0.0 and self.now_s - self.last_cmd_s > timeout:
            self.wheels_cmd = (0.0, 0.0)
        self.robot.command_wheels(*self.wheels_cmd)
        legs = None
        if self.person is not None:
            # the person walks round the robot as round a passer-by (PASS_M): a person steps
            # round a robot in their way (none of the recordings' presses is the person's),
            # unless the world has them bump into it
            self.person.step(self.tick_s, self.robot.pose[:2], self.robot.radius_m,
                             walkers=[(o.x, o.y) for o in self.others],
                             round_robot=not self.person.config.bumps_into_robot)
            legs = self.person.legs()
            self.person_taps()
        self.legs = legs                # the person's, for the marker
        person = [] if self.person is None else [
            (self.person.x, self.person.y, self.person.reach_m)]
        for other in self.others:       # the other walkers' legs: seen and bumped alike
            other.step(self.tick_s, self.robot.pose[:2], self.robot.radius_m, person)
            legs = other.legs() if legs is None else np.vstack((legs, other.legs()))
        self.robot.step(self.tick_s, legs)
        self.ticks += 1
        out = []
        odom_due = self.ticks % self.odom_every == 0
        sensors_due = self.ticks % self.sensor_every == 0
        scan_due = self.ticks % self.scan_every == 0
        if odom_due or sensors_due or scan_due:
            stamp = self.stamp()
            if odom_due or sensors_due:
                self.odometry_messages(stamp, out, wanted, truth=odom_due, sensors=sensors_due)
            if scan_due:
                self.scan_messages(stamp, legs, out, wanted)
        if self.scan_latency_ticks > 0:
            out = self.delay_scans(out)
        if self.faults.changed:
            self.faults.changed = False
            out.append(('sim/faults', String(data=self.faults.describe())))
        if not self.uplink.perfect:
            for item in out:
                if item[0] in LINK_TOPICS:
                    self.uplink.send(self.now_s, item)
            out = [item for item in out if item[0] not in LINK_TOPICS] + \
                self.uplink.due(self.now_s)
        return out

    def delay_scans(self, out):
        """out with its scans held back scan_latency_ticks, and the scans now due added:
        `scan` restamped with the time it goes out, the others keeping the sweep's."""
        due = self.ticks + self.scan_latency_ticks
        self.late_scans += [(due, topic, msg) for topic, msg in out if topic in SCAN_TOPICS]
        out = [item for item in out if item[0] not in SCAN_TOPICS]
        while self.late_scans and self.late_scans[0][0] <= self.ticks:
            _, topic, msg = self.late_scans.pop(0)
            if topic == 'scan':
                msg = copy.copy(msg)            # the sweep's message is stable_scan's too
                msg.header = copy.copy(msg.header)
                msg.header.stamp = self.stamp()
            out.append((topic, msg))
        return out

    def apply_fault_events(self, started):
        """The one-shot faults that started this tick."""
        for f in started:
            self.log('info', 'neato_sim: fault started at %.2f s: %s' % (self.now_s, f.describe()))
            if f.name == 'odom_reset':
                self.reset_odom()
            elif f.name == 'odom_jump':
                self.set_odom(sim_faults.jumped_pose(self.robot.odom_pose, f.arg))
            elif f.name == 'clock_back':
                self.back_ticks += sim_faults.clock_back_ticks(f, self.ticks - self.back_ticks,
                                                               self.tick_s)
            elif f.name == 'clock_stop':
                self.pause_wall_s = f.duration_s

    # --- outgoing messages: the one place where sensor data leaves the simulator ------------

    def odometry_messages(self, stamp, out, wanted=None, truth=True, sensors=True):
        """The robot's sensor topics (odom, tf, bump, accel, encoders; with sensors) and the
        simulator's own for the scorer (ground truth, contact, person; with truth)."""
        def want(topic):
            due = sensors if topic in SENSOR_TOPICS else truth
            return due and (wanted is None or topic in wanted)
        r = self.robot
        (x, y, q), _ = sim_faults.odom_message_fields(self.faults, self.now_s, r.odom_pose)
        if want('odom'):
            odom = odometry_msg(stamp, neato.ODOM_FRAME, (x, y, r.odom_pose.yaw),
                                r.odom_twist_mps_radps, POSE_COVARIANCE, self.odom_child_frame)
            o = odom.pose.pose.orientation
            o.x, o.y, o.z, o.w = q
            out.append(('odom', odom))
        # a bad quaternion goes out on odom only: tf2 would refuse it (TF carries the pose)
        if want('tf'):
            out.append(('tf', transform_msg(stamp, neato.ODOM_FRAME, self.odom_child_frame,
                                            (x, y, r.odom_pose.yaw))))
        if want('sim/ground_truth'):
            out.append(('sim/ground_truth', odometry_msg(stamp, WORLD_FRAME, r.pose,
                                                         r.twist_mps_radps, 0.0)))
        if want('sim/contact'):
            out.append(('sim/contact', Int8MultiArray(
                data=[int(f) for f in contact_sectors(r.contacts)])))
        if want('bump'):
            bump = sim_faults.corrupt_bump(self.faults, self.now_s, r.bump)
            out.append(('bump', Int8MultiArray(data=[int(s) for s in bump])))
        if want('accel'):
            out.append(('accel', Float32MultiArray(data=list(r.accel_reading()))))
        if want('encoders'):
            out.append(('encoders', Float32MultiArray(data=list(r.encoders_m))))
        if self.person is not None and want('sim/person'):
            msg = PoseStamped()
            msg.header.stamp, msg.header.frame_id = stamp, WORLD_FRAME
            msg.pose.position.x, msg.pose.position.y = self.person.x, self.person.y
            set_quaternion(msg.pose.orientation, self.person.heading_rad)
            out.append(('sim/person', msg))

    def scan_messages(self, stamp, legs, out, wanted=None):
        def want(topic):
            return wanted is None or topic in wanted
        if want('scan') or want('stable_scan') or want('projected_stable_scan'):
            true_ranges = self.laser.scan(self.world, self.robot.pose, legs)
            scan_out = sim_faults.corrupt_scan(self.faults, true_ranges,
                                               neato.SCAN_ANGLE_MIN_RAD, neato.SCAN_INCREMENT_RAD,
                                               self.laser_frame, self.laser.no_return,
                                               self.fault_rng)
            # None: laser_frozen, nothing goes out; held back: an empty scan repeated
            if scan_out is not None and not self.held_back(scan_out):
                scan = LaserScan()
                scan.header.stamp, scan.header.frame_id = stamp, scan_out.frame_id
                scan.angle_min, scan.angle_max = scan_out.angle_min, scan_out.angle_max
                scan.angle_increment = scan_out.angle_increment
                scan.scan_time = neato.SCAN_TIME_S
                scan.range_min, scan.range_max = neato.SCAN_RANGE_MIN_M, neato.SCAN_RANGE_MAX_M
                scan.ranges = scan_out.ranges.tolist()
                scan.intensities = [SCAN_INTENSITY] * len(scan.ranges)
                out.append(('scan', scan))
                out.append(('stable_scan', scan))
                if want('projected_stable_scan'):
                    out.append(('projected_stable_scan', self.projected(stamp, scan_out)))
        if self.person is not None and want('sim/person_marker'):
            out.append(('sim/person_marker', self.person_marker(stamp, self.legs)))

    def held_back(self, scan_out):
        """True for a scan the Neato's driver does not publish: one identical to the one it
        published before (NEATO.md). With range noise on, only a scan with no return at all
        repeats exactly (open space: nothing within 5 m; or a blind laser), so only such a
        scan is held back, never one with returns (with noise off, every scan of a robot
        standing still would be). The course's Gazebo publishes every scan."""
        if self.profile.repeats_empty_scans:
            return False
        shape = None
        if np.all(scan_out.ranges == self.laser.no_return):
            shape = (scan_out.frame_id, len(scan_out.ranges), scan_out.angle_min,
                     scan_out.angle_increment)
        last, self.last_empty_scan = self.last_empty_scan, shape
        return shape is not None and shape == last

    def projected(self, stamp, scan_out):
        """The scan's returns (a faults.ScanOut) as a PointCloud2 in odom, through odometry."""
        points = neato.scan_to_points(scan_out.ranges, scan_out.angle_min,
                                      scan_out.angle_increment)
        xy = to_parent_array(self.robot.odom_pose, points.xy)
        header = Header(stamp=stamp, frame_id=neato.ODOM_FRAME)
        return point_cloud2.create_cloud_xyz32(
            header, [(float(x), float(y), neato.LASER_Z_M) for x, y in xy])

    def static_transforms(self):
        """base_link -> the laser frame and world -> odom (tf_static keeps one message); in the
        gazebo profile also base_footprint -> base_link (the same pose)."""
        self.statics_changed = False
        stamp = self.stamp()
        laser = transform_msg(stamp, neato.BASE_FRAME, self.laser_frame, neato.LASER_POSE)
        laser.transform.translation.z = neato.LASER_Z_M
        out = [laser, transform_msg(stamp, WORLD_FRAME, neato.ODOM_FRAME, self.world_to_odom)]
        if self.odom_child_frame != neato.BASE_FRAME:
            out.append(transform_msg(stamp, self.odom_child_frame, neato.BASE_FRAME,
                                     (0.0, 0.0, 0.0)))
        return out

    # --- markers -----------------------------------------------------------------------------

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


def set_quaternion(q, yaw_rad):
    q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw_rad)


def odometry_msg(stamp, frame, pose, twist, covariance, child_frame=neato.BASE_FRAME):
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id = stamp, frame
    msg.child_frame_id = child_frame
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose[0], pose[1]
    set_quaternion(msg.pose.pose.orientation, pose[2])
    if covariance:
        cov = [0.0] * 36
        cov[0] = cov[7] = cov[14] = covariance
        msg.pose.covariance = cov
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = twist
    return msg


def transform_msg(stamp, parent, child, pose):
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y = pose[0], pose[1]
    set_quaternion(t.transform.rotation, pose[2])
    return t
