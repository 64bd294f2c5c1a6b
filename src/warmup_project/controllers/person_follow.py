"""PersonFollow: keep a walking person ~follow_m ahead; stop when they are lost; end on a bump.

Each new scan goes to the person estimator (perception.person), with the odometry pose so that
the robot's own motion does not move the person:
  method 'tracker'   PersonTracker: walls out, leg clusters, the person-sized candidate
                     nearest the track's prediction within ~gate_m, coasting ~coast_s
                     through missing beams; a new track starts in the front window (and
                     all round within its range while the track is on furniture).
  method 'baseline'  the original's: the centre of mass of the points in the front window.
control.person_law turns the estimate into (v, w): proportional on distance and bearing, the
person's forward speed fed forward (tracker only), reversing limited and never with something
close behind (in the latest scan or the memory below). No estimate (never locked, or lost):
the robot stops and waits. Whatever the estimate, the tracker's robot does not drive into
what the laser sees ahead: its forward speed is limited by the body's sweep through the last
memory_s of scans (control.clearance, ahead only: stop_ahead_m from the centre, slowing
before), so a wrong estimate (a chair behind the person, a passer-by) never takes it through
a leg, a box or a waiting walker. Where that memory holds something on the straight way to
the person (a chair they walked past), the tracker's robot steers at the nearest heading
whose way is free instead (control.detour, up to ~detour_rad off the person's bearing), and
drives round it rather than wait behind it.
The points within PERSON_CLEAR_M of each scan's estimate are left out of that memory: the
followed person's steps of a second ago lie between the robot and them, and would hold it
back (the law keeps the distance to the person). The baseline drives as the original did.

step() returns 'bumped' as soon as a bump switch is pressed (also a press shorter than one
control period); a switch already closed when run() starts (stuck, or still held from the press
that ended the last run) is ignored until it opens. While a front switch is so held the robot
backs off at BACKOFF_MPS (or max_reverse_mps if slower), at most HELD_BACKOFF_M from where the
run began and only with rear_margin_m (at least BACKOFF_REAR_MARGIN_M) free behind (the
latest scan and the points seen behind in the last rear_memory_s), and follows as usual
otherwise (cmd_guard refuses it forward): a person whose leg touched the front of the robot
as the square ended waited for it to move, neither moved, and the next press went unseen. A
switch stuck closed costs one such short back-off, no more.
reset() forgets the track and the press, so that a new run() follows again; what was seen
behind is kept (in odom, for rear_memory_s: a state machine's square just drove past it).
The state machine builds it as PersonFollow(param_ns='~follow/').

Markers on person_follow/markers (base_link): the person estimate (sphere: green when seen in
this scan, yellow while coasting) and the front window (line strip).

Params (besides the base's rate_hz, stale_s, max_linear_mps, max_angular_radps): see PARAMS.
"""
import math

import numpy as np
import rospy

from warmup_project import markers, neato
from warmup_project.control.bump_reaction import BACKOFF_MPS
from warmup_project.control.clearance import (BACKOFF_REAR_MARGIN_M, DEFAULT_STOP_AHEAD_M,
                                              ClearanceLimit, rear_clearance)
from warmup_project.control import detour
from warmup_project.control.person_law import (
    DEFAULT_FEEDFORWARD, DEFAULT_FOLLOW_M, DEFAULT_K_BEARING, DEFAULT_K_DISTANCE,
    DEFAULT_MAX_REVERSE_MPS, DEFAULT_REAR_MARGIN_M, MIN_FOLLOW_M, PersonLaw)
from warmup_project.controllers.base import BUMPED, WARN_PERIOD_S, Controller, run_node
from warmup_project.params import Param
from warmup_project.perception import person
from warmup_project.perception.person_tracker import PERSON_RADIUS_M
from warmup_project.perception.scan_memory import MEMORY_S, MEMORY_SCANS, ScanMemory

TRACKER, BASELINE = 'tracker', 'baseline'
DEFAULT_WINDOW_BEARING_RAD = math.radians(45.0)
DEFAULT_WINDOW_RANGE_M = 2.0
MAX_WINDOW_RANGE_M = neato.SCAN_RANGE_MAX_M
WINDOW_ARC_STEPS = 16               # segments of the window's arc in its marker
PERSON_MARKER_M = 0.25
PERSON_CLEAR_M = PERSON_RADIUS_M    # the followed person's points: not in the way ahead
REAR_MEMORY_S = 5.0                 # what was seen behind is remembered this long (~rear_memory_s):
                                    # the Neato misses the same beams scan after scan (seconds of
                                    # a post behind unseen), and a thing near the back is nearer
                                    # the laser than it sees: only a memory keeps it
REAR_KEEP_M = 0.6                   # ...the points this near the body's back and sides
REAR_MEMORY_SCANS = 40              # ...of at most this many scans
HELD_BACKOFF_M = 0.10               # a front switch held at the start: back off this far at
                                    # most (a touch opens within millimetres)
NS_PERSON, NS_WINDOW = 'person', 'window'


class PersonFollow(Controller):
    NAME = 'person_follow'
    NEEDS = ('odom', 'scan')
    PARAMS = (
        Param('follow_m', DEFAULT_FOLLOW_M, 'distance to keep to the person, m (the laser sees '
              'nothing under 0.2 m)', low=MIN_FOLLOW_M, high=3.0),
        Param('method', TRACKER, "'tracker' (leg clusters, walls out, a gated track) or "
              "'baseline' (the original's centre of mass of the front window)",
              choices=(TRACKER, BASELINE)),
        Param('window_bearing_rad', DEFAULT_WINDOW_BEARING_RAD, 'half-width of the front '
              'window, rad (baseline: the points averaged; tracker: where a track may start)',
              low=0.05, high=math.pi),
        Param('window_range_m', DEFAULT_WINDOW_RANGE_M, 'depth of the front window, m',
              low=0.3, high=MAX_WINDOW_RANGE_M),
        Param('k_distance', DEFAULT_K_DISTANCE, 'm/s of speed per m of distance error',
              low=0.0, high=10.0),
        Param('k_bearing', DEFAULT_K_BEARING, 'rad/s of turn per rad of bearing',
              low=0.0, high=20.0),
        Param('feedforward', DEFAULT_FEEDFORWARD, "tracker: fraction of the person's forward "
              'speed added to the command (0: the original law)', low=0.0, high=2.0),
        Param('gate_m', person.GATE_M, "tracker: a candidate this near the track's prediction "
              'continues it, m', low=0.05, high=2.0),
        Param('coast_s', person.COAST_S, 'tracker: keep the track this long unseen, s',
              low=0.0, high=10.0),
        Param('max_reverse_mps', DEFAULT_MAX_REVERSE_MPS, 'fastest backing off, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS),
        Param('rear_margin_m', DEFAULT_REAR_MARGIN_M, 'no backing off with anything this near '
              'behind the body, m', low=0.0, high=2.0),
        Param('stop_ahead_m', DEFAULT_STOP_AHEAD_M, 'no driving on with something this near '
              'ahead in the body\'s way (from the centre), m; slower before it (0: off)',
              low=0.0, high=2.0),
        Param('detour_rad', detour.MAX_OFFSET_RAD, 'tracker: with something on the straight '
              "way to the person, steer at the nearest heading, in %.0f deg steps, at most this "
              "far off the person's bearing, whose way is free for %.1f m (0: never, wait "
              'behind it), rad' % (math.degrees(detour.STEP_RAD), detour.REACH_M),
              low=0.0, high=math.pi / 2.0),
        Param('memory_s', MEMORY_S, "the laser's points are remembered this long for "
              'stop_ahead_m (at most %d scans), s' % MEMORY_SCANS, low=0.0, high=2.0),
        Param('rear_memory_s', REAR_MEMORY_S, 'the points behind the body are remembered this '
              'long for rear_margin_m (at most %d scans), s' % REAR_MEMORY_SCANS,
              low=0.0, high=8.0),
    )

    def __init__(self, param_ns='~', overrides=None, **kwargs):
        super(PersonFollow, self).__init__(param_ns, overrides, **kwargs)
        p = self.params
        self.law = PersonLaw(p.follow_m, p.k_distance, p.k_bearing,
                             p.feedforward if p.method == TRACKER else 0.0,
                             p.max_linear_mps, p.max_angular_radps, p.max_reverse_mps,
                             p.rear_margin_m)
        if p.method == TRACKER:
            self.estimator = person.PersonTracker(
                gate_m=p.gate_m, coast_s=p.coast_s, acquire_bearing_rad=p.window_bearing_rad,
                acquire_range_m=p.window_range_m)
        else:
            self.estimator = person.CentroidBaseline(p.window_bearing_rad, p.window_range_m)
        self.clearance = ClearanceLimit(neato.ROBOT_RADIUS_M, stop_ahead_m=p.stop_ahead_m,
                                        side_margin_m=None)
        self.memory = ScanMemory(window_s=p.memory_s)
        self.detour = detour.Detour(neato.ROBOT_RADIUS_M, max_offset_rad=p.detour_rad)
        self.rear_memory = ScanMemory(window_s=p.rear_memory_s, max_scans=REAR_MEMORY_SCANS)
        self.person = None          # the latest PersonEstimate (base_link) or None
        self._scan_used = None      # the scan object last given to the estimator
        self._bump_latched = False
        self._held_at_start = False
        self._held_from = None
        self._ever_locked = False

    # --- the bumper ---------------------------------------------------------------------

    def on_bump_pressed(self):
        if not self._held_at_start:
            self._bump_latched = True

    def begin(self):
        # a press remembered from before this run (another behaviour was driving) is not ours,
        # and neither is a switch still closed now (stuck, or the press that ended the last
        # run): only a press after every switch has opened ends this run
        super(PersonFollow, self).begin()
        self._bump_latched = False
        self._held_at_start = neato.any_pressed(self.bump)
        self._held_from = self.pose     # where a back-off from a held switch is measured from

    def reset(self):
        super(PersonFollow, self).reset()
        self.estimator.reset()
        self.memory.reset()
        self.detour.reset()
        self.person = None
        self._scan_used = None
        self._bump_latched = False
        self._ever_locked = False

    def status(self):
        """One line for the state machine's status: where the person is."""
        person = self.person        # read once: the run loop may clear it meanwhile
        if person is None:
            return 'no person'
        return 'person at %.2f m, %.0f deg' % (person.range_m, math.degrees(person.bearing_rad))

    # --- the behaviour --------------------------------------------------------------------

    def step(self, now_s):
        if self._held_at_start and not neato.any_pressed(self.bump):
            self._held_at_start = False
        if self._bump_latched or (neato.any_pressed(self.bump) and not self._held_at_start):
            rospy.loginfo('%s: bumped; stopping' % self.NAME)
            return BUMPED
        linear, angular = self.follow(now_s)
        if self._held_at_start and neato.front_pressed(self.bump) and self.may_back_off():
            rospy.loginfo_throttle(WARN_PERIOD_S, '%s: the front bumper is still pressed; '
                                   'backing off' % self.NAME)
            return -min(BACKOFF_MPS, self.params.max_reverse_mps), 0.0
        return linear, angular

    def may_back_off(self):
        """A back-off from a switch held since the start: not yet HELD_BACKOFF_M from where the
        run began, and free space behind."""
        if self._held_from is None:
            self._held_from = self.pose
        backed = math.hypot(self.pose.x - self._held_from.x, self.pose.y - self._held_from.y)
        margin = max(BACKOFF_REAR_MARGIN_M, self.params.rear_margin_m)
        return backed < HELD_BACKOFF_M and self.behind_m(self.io.now_s()) > margin

    def behind_m(self, now_s):
        """Free space behind the body (clearance.rear_clearance) in the latest scan and the
        points seen behind in the last rear_memory_s: the laser misses the same beams for
        seconds, and a thing close behind the back is nearer the laser than it can see, so
        the latest scan alone often held nothing behind, and a back-off drove into a post."""
        points = self.rear_memory.points(now_s, self.pose)
        if self.scan is not None:
            points = np.vstack((points.reshape(-1, 2), self.scan.xy))
        return rear_clearance(points, neato.ROBOT_RADIUS_M)

    def follow(self, now_s):
        """(linear, angular) to follow the person, from the latest scan and pose."""
        if self.scan is not self._scan_used:
            self._scan_used = self.scan
            had = self.person is not None
            # the scan's points as seen from where the robot was, then the track from here
            self.person = self.estimator.update(self.scan.xy, self.scan_time_s,
                                                self.seen_from())
            self.remember(self.person)
            if self.person is not None:
                self.person = self.estimator.predict(now_s, self.pose)
            if self.person is not None and not had:
                rospy.loginfo('%s: person %s at %.2f m, %.0f deg' % (
                    self.NAME, 'found again' if self._ever_locked else 'found',
                    self.person.range_m, math.degrees(self.person.bearing_rad)))
                self._ever_locked = True
        elif self.person is not None:
            # between scans: the track seen from where the robot is now
            self.person = self.estimator.predict(now_s, self.pose)
        if self.person is None:
            rospy.loginfo_throttle(WARN_PERIOD_S, '%s: %s; waiting' % (
                self.NAME, 'person lost' if self._ever_locked else 'no person in the window'))
            return 0.0, 0.0
        behind = self.behind_m(now_s)
        linear, angular = self.law.compute(self.person.range_m, self.person.bearing_rad,
                                           self.person.vx_mps, behind)
        guarded = self.params.stop_ahead_m > 0.0 and self.params.method == TRACKER
        ahead = self.memory.points(now_s, self.pose) if guarded else None
        if linear > 0.0 and guarded and self.params.detour_rad > 0.0:
            # driving on: round a chair between the robot and the person, not wait behind
            # it (no free way: steer at the person, and the clearance limit below holds the
            # robot); backing off from a person too near, it faces them
            heading = self.detour.compute(ahead, self.person.bearing_rad, self.person.range_m)
            if heading is not None and heading != self.person.bearing_rad:
                linear, angular = self.law.compute(self.person.range_m, heading,
                                                   self.person.vx_mps, behind)
        if linear > 0.0 and guarded:
            limit, blocked = self.clearance.compute(ahead, linear)
            if blocked:
                rospy.loginfo_throttle(WARN_PERIOD_S, '%s: something in the way ahead; '
                                       'not driving on' % self.NAME)
            linear = min(linear, limit)
        return linear, angular

    def remember(self, seen):
        """Add the latest scan to the memory of what may be in the way, without the points
        near seen (the person estimate in the scan's base_link, or None)."""
        xy = self.scan.xy
        behind = xy[(xy[:, 0] < 0.0) & (xy[:, 0] > -(neato.ROBOT_RADIUS_M + REAR_KEEP_M)) &
                    (np.abs(xy[:, 1]) <= neato.ROBOT_RADIUS_M + REAR_KEEP_M)]
        self.rear_memory.add(self.scan_time_s, self.seen_from(), behind)
        if seen is not None and len(xy):
            xy = xy[(xy[:, 0] - seen.x_m) ** 2 + (xy[:, 1] - seen.y_m) ** 2 > PERSON_CLEAR_M ** 2]
        self.memory.add(self.scan_time_s, self.seen_from(), xy)

    def draw(self):
        frame = neato.BASE_FRAME
        p = self.params
        half, depth = p.window_bearing_rad, p.window_range_m
        arc = [(depth * math.cos(-half + 2.0 * half * k / WINDOW_ARC_STEPS),
                depth * math.sin(-half + 2.0 * half * k / WINDOW_ARC_STEPS))
               for k in range(WINDOW_ARC_STEPS + 1)]
        out = [markers.line_strip(NS_WINDOW, 0, frame, [(0.0, 0.0)] + arc, color='cyan',
                                  closed=True)]
        if self.person is None:
            out.append(markers.delete(NS_PERSON, 0, frame))
        else:
            out.append(markers.sphere(NS_PERSON, 0, frame, self.person.xy,
                                      color='green' if self.person.seen else 'yellow',
                                      diameter_m=PERSON_MARKER_M))
        return out


def main():
    run_node(PersonFollow, 'person_follow')
