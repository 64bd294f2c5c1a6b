"""DriveSquare: drive a square (any regular polygon with right-angle turns) on odometry.

The sequencing and the control law are control/square.py's SquareSequencer; this class
wires it to the robot. run() returns 'done' when the last turn is finished; reset()
plans a fresh square from wherever the robot is at the next step, so the state machine
can call reset() and run() again after every bump.

Params (~ private, or under the namespace given to the constructor):
  side_m (1.0)                 side length, m
  sides (4)                    number of sides
  turn ('left')                'left' or 'right'
  linear_mps (0.3)             top speed on a side, m/s
  angular_radps (2.0)          top turn rate, rad/s (the common max_angular_radps caps it too)
  position_tolerance_m (0.005) a side ends this close to its corner (along the side)
  angle_tolerance_rad (0.01)   a turn ends this close to its heading
  min_linear_mps (0.03), linear_gain (3.0 1/s), linear_decel_mps2 (0.5)      approach
  min_angular_radps (0.1), angular_gain (4.0 1/s), angular_decel_radps2 (6.0) turn approach
  heading_gain (3.0 1/s), cross_track_gain (3.0 1/m), max_hold_radps (0.6)   heading hold
  stop_ahead_m (0.32)          pause a side while the laser sees something this near ahead
                               of the centre, where the body's disc driven on would meet it
                               (control.clearance.sweep_ahead_m; 0 = never pause, and never
                               slow down for what the laser sees)
  blocked_timeout_s (4.0)      give the square up (run() returns 'done', with a warning)
                               after a pause this long: the way counts as clear again only
                               after 1 s with nothing ahead, so missing beams do not restart it;
                               a square held still this long for unusable data (a laser that
                               stopped, see needs()) is given up too
  memory_s (1.0)               the laser's points are remembered this long (in odom)
  fit_square (true)            plan the square where the laser sees room for it: of the four
                               squares with a corner at the start and the same turns, the
                               first free one (control/square_fit.py): straight on, else first
                               turned a quarter (its square still ahead), the other quarter, or
                               half round (the robot turns to the first side first, and ends
                               facing the way it started); it looks FIT_WAIT_S at the room
                               first, standing (one scan misses most beams)
The square runs on odometry alone; the laser, when it is there and fresh, only slows it
down and pauses it (control/clearance.py: slower as something comes nearer ahead, a crawl
with something right beside the body that is not background, a pause in front of it), judged
on the points of the last memory_s of scans, since one scan misses half of the beams. What
is background (perception.background: seen in the same place in odom a second ago and more)
does not make it crawl, only keeps it under control.clearance.SETTLED_BESIDE_MPS within the
side margin: a table beside the way does not walk into the robot, and crawling past furniture
timed squares out. A person standing still beside it for a second is background too; what
lies ahead stops it, whatever it is. Scans swept while the robot turned fast are judged, not
remembered (their bearings are smeared). The state machine starts a square wherever the bump
happened, often with the person or a wall just ahead or beside,
and the real robot would otherwise drive its first side into them. A pause leaves the plan
as it is, so the square still closes once the way is clear.
Markers on drive_square/markers (odom): the current target (sphere), the planned square
(line strip), the target heading during a turn (arrow).
"""
import math

import rospy

from warmup_project import markers, neato
from warmup_project.control import square, square_fit
from warmup_project.control.clearance import DEFAULT_STOP_AHEAD_M, ClearanceLimit
from warmup_project.controllers.base import Controller, DONE, WARN_PERIOD_S, run_node
from warmup_project.geometry import to_local, to_parent, to_parent_array, wrap_angle
from warmup_project.params import Param
from warmup_project.perception.background import StaticBackground
from warmup_project.perception.scan_memory import ScanMemory
from warmup_project.perception.wall_runs import SENSOR_XY

_D = square.SquareConfig()
ARROW_M = 0.3           # length of the target-heading arrow
TARGET_DIAMETER_M = 0.12
CLEAR_S = 1.0           # the way counts as clear again after this long with nothing ahead
OPEN_SPACE_LOG_S = 10.0  # the square running on odometry in open space: said this often
OPEN_SPACE_M = 4.0      # an empty scan is open space only after one whose returns all lay at
                        # least this far (or none): in one sweep nothing nearer leaves the
                        # laser's 5 m; an empty scan right after a nearer return is a blind laser
FIT_WAIT_S = 0.6        # fit_square: the scans of this long after a reset are looked at (the
                        # Neato misses half of its beams, in runs) before the square is planned
SMEARED_RAD = 0.1       # a scan seen this much turned from the one before (0.5 rad/s at the
                        # Neato's 5 Hz) is smeared: judged, but not remembered as background


class DriveSquare(Controller):
    NAME = 'drive_square'
    NEEDS = ('odom',)           # the square runs on odometry; the laser keeps it off things:
                                # once a scan has come, scans are needed too (needs())
    BLIND_IS_UNUSABLE = False   # a scan with no return in range is open space to the square,
                                # nothing ahead to stop for (but one right after returns
                                # within OPEN_SPACE_M is a blind laser: on_scan refuses it)
    PARAMS = (
        Param('side_m', _D.side_m, 'side length, m', low=0.05, high=20.0),
        Param('sides', _D.sides, 'number of sides', low=1, high=100),
        Param('turn', _D.turn, 'turn direction at each corner', choices=tuple(square.TURN_SIGN)),
        Param('linear_mps', _D.linear_mps, 'top speed on a side, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS, low_open=True),
        Param('angular_radps', _D.angular_radps, 'top turn rate, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS, low_open=True),
        Param('position_tolerance_m', _D.position_tolerance_m, 'side end tolerance, m',
              low=0.001, high=0.5),
        Param('angle_tolerance_rad', _D.angle_tolerance_rad, 'turn end tolerance, rad',
              low=0.001, high=0.5),
        Param('min_linear_mps', _D.min_linear_mps, 'speed floor on approach, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS, low_open=True),
        Param('linear_gain', _D.linear_gain, 'proportional approach gain, 1/s',
              low=0.0, low_open=True),
        Param('linear_decel_mps2', _D.linear_decel_mps2, 'approach deceleration, m/s^2',
              low=0.0, low_open=True),
        Param('min_angular_radps', _D.min_angular_radps, 'turn-rate floor on approach, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS, low_open=True),
        Param('angular_gain', _D.angular_gain, 'proportional turn gain, 1/s',
              low=0.0, low_open=True),
        Param('angular_decel_radps2', _D.angular_decel_radps2, 'turn deceleration, rad/s^2',
              low=0.0, low_open=True),
        Param('heading_gain', _D.heading_gain, 'heading hold gain, 1/s', low=0.0),
        Param('cross_track_gain', _D.cross_track_gain, 'steering toward the line, 1/m', low=0.0),
        Param('max_hold_radps', _D.max_hold_radps, 'heading hold turn-rate cap, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS),
        Param('stop_ahead_m', DEFAULT_STOP_AHEAD_M, 'pause while something is this near ahead, '
              'm (0 = never)', low=0.0, high=3.0),
        Param('blocked_timeout_s', 4.0, 'give the square up after a pause this long, s',
              low=0.1, high=600.0),
        Param('memory_s', 1.0, "the laser's points are remembered this long, s",
              low=0.0, high=10.0),
        Param('fit_square', True, 'plan the square where the laser sees room for it: of the '
              'four with a corner at the start and the same turns, the first free one '
              '(control/square_fit.py; false: always straight on)'),
    )

    def __init__(self, param_ns='~', overrides=None, **kwargs):
        super(DriveSquare, self).__init__(param_ns, overrides, **kwargs)
        p = self.params
        self.sequencer = square.SquareSequencer(square.SquareConfig(
            **{name: getattr(p, name) for name in square.SquareConfig._fields}))
        self.state = square.CALC_FORWARD
        self.clearance = ClearanceLimit(neato.ROBOT_RADIUS_M, stop_ahead_m=p.stop_ahead_m)
        self.memory = ScanMemory(window_s=p.memory_s)
        self.fit_memory = ScanMemory(window_s=FIT_WAIT_S)  # what fit_square looks at
        self.background = StaticBackground()
        self._judged_scan = None    # the scan last judged against the background
        self._judged_yaw = None     # the yaw it was seen from
        self.unsettled = ScanMemory(window_s=p.memory_s)   # the points that are not background
        self.blocked_since_s = None
        self.clear_since_s = None
        self._fit_from_s = None     # when the first step after reset() looked for room
        self._nearest_m = None      # the nearest return of the latest scan that had one
        self._blind = False         # an empty scan came right after a near return

    def on_scan(self, msg):
        """The base's, then: a scan with no return right after one with a return nearer than
        OPEN_SPACE_M is a laser gone blind, not open space, and is refused (the square
        pauses, and is given up after blocked_timeout_s) until a scan with a return comes."""
        before = self.scan
        super(DriveSquare, self).on_scan(msg)
        scan = self.scan
        if scan is None or scan is before:
            return                  # refused by the base (its fault stands), or none yet
        if len(scan):
            self._nearest_m = float(scan.range_m.min())
            self._blind = False
            return
        if self._nearest_m is not None and self._nearest_m < OPEN_SPACE_M:
            self._blind = True
        self._nearest_m = None
        if self._blind:
            self.refuse_scan('the laser went blind: no return at all right after a scan with '
                             'returns within %.0f m' % OPEN_SPACE_M)

    @property
    def laser_seen(self):
        """A readable scan has come (the base keeps only those in self.scan): from then on
        one is needed."""
        return self.scan is not None

    def needs(self):
        """odom, and once a readable scan has come (with stop_ahead_m > 0), the scan too: a
        laser that stops (frozen, gone) or sends scans that cannot be read or placed (no
        transform) pauses the square, with a warning, until it is back (the robot does not
        drive on blind to what it was watching for); a robot that never had a laser drives
        the square on odometry alone, as the 2017 robot did. In open space (in_open_space)
        the scan is not needed: no new one is coming."""
        if self.laser_seen and self.params.stop_ahead_m > 0.0 and not self.in_open_space():
            return ('odom', 'scan')
        return self.NEEDS

    def in_open_space(self):
        """True while the latest scan was readable with no return in range, came after an
        empty one or one with no return nearer than OPEN_SPACE_M (else it is a blind laser:
        on_scan), and nothing unusable has come since. The Neato's driver publishes no scan
        identical to the one before: in open space (nothing within the laser's range) one
        empty scan comes, then none until something is in range. That silence is the same
        empty scan, not a laser that stopped, and there is nothing to stop for in it. (A
        laser that dies right after an empty scan cannot be told from it; the square then
        runs on odometry, as it does with no laser at all.)"""
        if self.scan is None or len(self.scan) or self.input_fault('scan') is not None:
            return False
        if self.scan_time_s is not None and self.io.now_s() - self.scan_time_s > \
                self.params.stale_s:
            rospy.loginfo_throttle(OPEN_SPACE_LOG_S, '%s: no scan since one with no return in '
                                   'range: open space (the Neato does not repeat a scan); the '
                                   'square runs on odometry' % self.NAME)
        return True

    def stopped_for(self, now_s, waited_s, why):
        """A square under way that has stood blocked_timeout_s for unusable data (a laser
        that stopped, odometry gone bad) is given up, as one blocked by something ahead is:
        the state machine then goes back to following."""
        if self.sequencer.corners is not None and not self.sequencer.done and \
                waited_s > self.params.blocked_timeout_s:
            rospy.logwarn('%s: stopped for %.0f s (%s); square given up'
                          % (self.NAME, waited_s, why))
            return DONE
        return None

    def reset(self):
        super(DriveSquare, self).reset()
        self.sequencer.reset()
        self.state = self.sequencer.state
        self.background.reset()
        self._judged_scan = None
        self._judged_yaw = None
        self.unsettled.reset()
        self.fit_memory.reset()
        self.blocked_since_s = None
        self.clear_since_s = None
        self._fit_from_s = None

    def speed_limit(self, now_s, linear_mps):
        """(forward speed allowed, blocked) from the remembered laser points; no limit
        without a fresh scan (no laser ever: the square runs on odometry alone; a laser that
        stops pauses the square, see needs()) or with stop_ahead_m 0."""
        p = self.params
        if p.stop_ahead_m <= 0.0 or self.scan is None or self.scan_time_s is None or \
                now_s - self.scan_time_s > p.stale_s:
            return linear_mps, False
        beside = self.unsettled.points(now_s, self.pose) if self._judged_scan is not None \
            else None
        return self.clearance.compute(self.points_now(now_s, self.memory), linear_mps,
                                      self.remaining_m(), beside)

    def judge_scan(self):
        """The latest scan against the background memory (once per scan): its points that
        are not background are what the beside limit judges."""
        if self.params.stop_ahead_m <= 0.0 or self.scan is None or \
                self.scan is self._judged_scan or self.scan_time_s is None:
            return
        self._judged_scan = self.scan
        pose = self.seen_from()
        xy = self.scan.xy
        pts = to_parent_array(pose, xy)
        static, _ = self.background.evidence(self.scan_time_s, pts)
        turned = abs(wrap_angle(pose.yaw - self._judged_yaw)) \
            if self._judged_yaw is not None else 0.0
        self._judged_yaw = pose.yaw
        if turned <= SMEARED_RAD:
            laser = self.scan_laser_pose[:2] if self.scan_laser_pose is not None else SENSOR_XY
            self.background.add(self.scan_time_s, to_parent(pose, laser), pts)
        self.unsettled.add(self.scan_time_s, pose, xy[~static])

    def remaining_m(self):
        """How far the robot still drives straight ahead on this side (inf when turning)."""
        t = self.sequencer.target
        if t is None or t.kind != 'point' or self.pose is None:
            return math.inf
        return max(0.0, to_local(self.pose, (t.x, t.y))[0])

    def plan(self, now_s):
        """Plan the square from here (once after reset()): turned to where it fits
        (~fit_square), from the scans of FIT_WAIT_S; straight on without a fresh scan.
        Returns False while it is still looking (the robot stands)."""
        p = self.params
        pose = (self.pose.x, self.pose.y, self.pose.yaw)
        if not all(math.isfinite(v) for v in pose):
            return False            # no plan from a pose that is no pose
        offset = 0.0
        if p.fit_square and self.scan is not None and self.scan_time_s is not None and \
                now_s - self.scan_time_s <= p.stale_s:
            points = self.points_now(now_s, self.fit_memory)
            if self._fit_from_s is None:
                self._fit_from_s = now_s
            if now_s - self._fit_from_s < FIT_WAIT_S:
                return False
            offset = square_fit.fit_offset(points, p.side_m, p.sides, square.TURN_SIGN[p.turn],
                                           neato.ROBOT_RADIUS_M)
            if offset != 0.0:
                rospy.loginfo('%s: something in the way of the square straight on; its first '
                              'side turned %.0f deg' % (self.NAME, math.degrees(offset)))
        self.sequencer.plan(pose, offset)
        return True

    def step(self, now_s):
        self.judge_scan()
        if self.sequencer.corners is None and not self.plan(now_s):
            return 0.0, 0.0
        self.state, linear, angular = self.sequencer.step(self.pose)
        if self.sequencer.done:
            return DONE
        blocked = False
        if linear > 0.0:
            limit, blocked = self.speed_limit(now_s, linear)
            linear = min(linear, limit)
        if blocked:
            self.clear_since_s = None
            if self.blocked_since_s is None:
                self.blocked_since_s = now_s
            if now_s - self.blocked_since_s > self.params.blocked_timeout_s:
                rospy.logwarn('%s: blocked for %.0f s; square given up'
                              % (self.NAME, now_s - self.blocked_since_s))
                return DONE
            rospy.loginfo_throttle(WARN_PERIOD_S, '%s: something ahead; pausing' % self.NAME)
            return 0.0, 0.0
        if self.blocked_since_s is not None:
            if self.clear_since_s is None:
                self.clear_since_s = now_s
            if now_s - self.clear_since_s >= CLEAR_S:
                self.blocked_since_s = self.clear_since_s = None
        return linear, angular

    def status(self):
        """One line for the state machine's status: the side and the state."""
        seq = self.sequencer
        if seq.done:
            return 'done'
        if self.blocked_since_s is not None:
            return 'paused: something ahead'
        if seq.side < 0:
            return 'turning to the first side'
        return 'side %d of %d, %s' % (min(seq.side + 1, self.params.sides), self.params.sides,
                                      self.state)

    def draw(self):
        seq = self.sequencer
        if seq.corners is None:
            return []
        frame = neato.ODOM_FRAME
        out = [markers.line_strip('plan', 0, frame, seq.corners, color='cyan')]
        t = seq.target
        if t is not None:
            out.append(markers.sphere('target', 0, frame, (t.x, t.y), color='green',
                                      diameter_m=TARGET_DIAMETER_M))
            vector = (ARROW_M * math.cos(t.yaw), ARROW_M * math.sin(t.yaw))
            out.append(markers.arrow('target_heading', 0, frame, (t.x, t.y), vector,
                                     color='orange' if t.kind == 'heading' else 'green'))
        return out


def main():
    run_node(DriveSquare, 'drive_square')
