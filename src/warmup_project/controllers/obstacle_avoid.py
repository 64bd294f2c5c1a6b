"""ObstacleAvoid: drive to a goal through obstacles along a planned path, or on a potential field.

The goal is given relative to the robot's start (~goal_x ahead, ~goal_y to the left, in the
start pose's frame) and fixed in odom at the first odometry message after construction or
reset(). step() returns 'done' within ~goal_tolerance_m of the goal. ~method chooses how:

'planner' (the default): the way is planned (control/local_planner.py). Every scan goes into
a local occupancy grid in odom (8 m square round the robot, through the laser pose the scan
was read with), and once a scan A* plans from the robot to the goal over it (to the window's
border nearest the goal when the goal lies outside), the path kept unless a new one is clearly
better or the old one is blocked. Paths keep the body ~planner_safe_margin_m off what the grid
holds where a way so wide exists, else ~planner_margin_m. With ~scan_match each scan is first
matched to the grid so far (perception/scan_match.py), and the odometry pose corrected by that
match is the one the grid, the plan, the pursuit and the goal's distance use: a long detour
drifts odometry by 0.1 to 0.2 m, the grid remembers where things were. Pure pursuit
(control/pursuit.py, ~lookahead_m) drives along the path, at up to ~cruise_mps; where the
arc of its command comes within ~arc_clearance_m of the points of the last ~memory_s of scans
(and those of the last ~near_memory_s near the body), the command is steered and slowed
(control/arc_clearance.py: the grid's cells put a path
between two table legs up to a few cm off the middle of the gap, the points do not). With no
path at all the robot stands still. The grid, the match and the plan are the scan callback's
work (on rospy's subscriber thread, once a scan, while run() runs), and step() on the control
loop only reads their latest path: a plan that takes 30 ms never holds back a command
(as move_base plans on a thread of its own beside its controller loop); a plan that raises
ends the run, stopped, with 'aborted'. When every plan has failed for ~unreachable_s (the goal
enclosed, or in an obstacle's inflation), or the robot has not once come GIVE_UP_PROGRESS_M
nearer the goal than ever before in ~give_up_s (each way the grid offered, through what it had
not seen, closed as it was seen), it logs why, stops, and step() returns 'unreachable'.

'field': the obstacle points of the last ~memory_s of scans and the goal, in base_link, go
through perception.field (attraction + repulsion, the dead-ahead steering onto a free corridor
and the local-minimum escape), and control.field_law turns the force into (v, w).

'field2017': the original's plain potential field, on the latest scan alone, with no reflex.

In 'planner' and 'field' a pressed bump switch starts the reflex of
control.bump_reaction.BumpReaction (back off, into free space only, then turn away; switches
that stay pressed ~bump_stuck_s through it are stuck, and are ignored, with a warning, until
they release).

Markers on obstacle_avoid/markers: the goal (sphere, odom), and the attractive (green),
repulsive (red) and summed (blue) forces as arrows from the robot (base_link); with 'planner'
the pursued point (yellow). With 'planner' also, for rviz: obstacle_avoid/grid
(nav_msgs/OccupancyGrid in odom, about 1 Hz) and obstacle_avoid/path (nav_msgs/Path in odom,
at every plan).
"""

import math
import threading

import numpy as np
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path

from warmup_project import markers, neato
from warmup_project.control import arc_clearance, field_navigator
from warmup_project.control.bump_reaction import (
    BACKOFF_MPS, BACKOFF_S, BUMP_STUCK_S, BUMP_TURN_RADPS, BUMP_TURN_S, BumpReaction)
from warmup_project.control.clearance import BACKOFF_REAR_MARGIN_M, rear_clearance
from warmup_project.control.field_law import (
    APPROACH_M, CRUISE_MPS, MAX_TURN_RADPS, SLOW_CLEARANCE_M, STOP_CLEARANCE_M, TURN_GAIN,
    FieldLaw)
from warmup_project.control.local_planner import (
    MARGIN_M, SAFE_MARGIN_M, GiveUpWatch, LocalPlanner)
from warmup_project.control.pursuit import GOAL_TOLERANCE_M as PURSUIT_ARRIVE_M, PurePursuit
from warmup_project.controllers.base import (
    ABORTED, DONE, UNREACHABLE, Controller)
from warmup_project.geometry import (
    compose, distance, inverse, quaternion_from_yaw, to_local, to_parent, to_parent_array)
from warmup_project.params import Param
from warmup_project.perception import field
from warmup_project.perception.scan_match import ScanMatcher
from warmup_project.perception.scan_memory import MEMORY_S, ScanMemory

# the methods: the original 2017 potential field, today's navigator on the field, the planner
FIELD2017, FIELD, PLANNER = 'field2017', 'field', 'planner'
# The obstacles world's goal, relative to the robot's start (worlds/obstacles.yaml)
DEFAULT_GOAL_X_M = 3.5
DEFAULT_GOAL_Y_M = 0.0
# done this near the goal by odometry: odometry drifts up to ~0.1 m over the obstacles world,
# so the true miss stays within 0.2 m
GOAL_TOLERANCE_M = 0.1
REAR_MARGIN_M = BACKOFF_REAR_MARGIN_M    # the reflex backs off only with this much free behind
ARROW_M_PER_FORCE = 0.5        # marker arrows: metres of arrow per unit of force
GOAL_MARKER_M = 0.2
LOOKAHEAD_MARKER_M = 0.1
# planner: no way to the goal in every plan for this long (some 15 scans) is unreachable; one
# noisy scan (a beam through a gap's edge, a person passing) must not end the run
UNREACHABLE_S = 3.0
# planner: GIVE_UP_PROGRESS_M nearer the goal than ever before not once in ~give_up_s is
# unreachable too (control/local_planner.GiveUpWatch):
# the grid is optimistic about what it has not seen, so behind a wall it cannot see (a dark
# one, or one the laser is too near) each way it offers closes only when driven to, and a goal
# shut in among such walls was tried way after way for the whole run (as move_base aborts
# after its recoveries fail)
GIVE_UP_S = 60.0
GIVE_UP_PROGRESS_M = 0.3
GRID_PERIOD_S = 1.0            # the grid to rviz at most this often (25,600 cells a message)
GRID_OCCUPIED, GRID_FREE, GRID_UNKNOWN = 100, 0, -1     # OccupancyGrid's values
# planner: pure pursuit's lookahead. Shorter than pursuit.LOOKAHEAD_M (0.4 m): a lookahead cuts
# a path's bends by about its length squared over twice the radius, and in the evaluator's
# scenes a bend often passes a corner with 0.05-0.1 m to spare
PURSUIT_LOOKAHEAD_M = 0.3
# planner: in a tight spot (the grid's nearest occupied cell less than this beyond the body)
# pure pursuit looks TIGHT_LOOKAHEAD_M ahead, at up to TIGHT_SPEED_FRACTION of ~cruise_mps: a
# lookahead of 0.3 m cut the bend after a gap between table legs by 3 cm, and the scenes'
# narrowest ways leave 5 cm; and it turns on the spot until the path is within
# TIGHT_TURN_IN_PLACE_RAD of its heading (an arc begun at 60 degrees swung it 4 cm into a wall)
TIGHT_CLEARANCE_M = 0.12
TIGHT_LOOKAHEAD_M = 0.15
TIGHT_SPEED_FRACTION = 0.6
TIGHT_TURN_IN_PLACE_RAD = math.radians(25.0)
NEAR_MEMORY_S = 3.0             # the arc guard keeps the points near the body this long...
NEAR_M = 0.4                    # ...within this of it: the arc's reach (1.2 s at 0.3 m/s)
NEAR_MEMORY_SCANS_PER_S = 6.0   # the Neato's laser gives 5 a second
NEAR_KEEP_M = 0.4               # a scan's points this much farther off are kept too (it moves)
NO_PATH, PURSUIT = 'no path', 'pursuit'


class ObstacleAvoid(Controller):
    NAME = 'obstacle_avoid'
    NEEDS = ('odom', 'scan')
    PARAMS = (
        Param('goal_x', DEFAULT_GOAL_X_M, 'goal ahead of the start pose, m', low=-50.0, high=50.0),
        Param('goal_y', DEFAULT_GOAL_Y_M, 'goal left of the start pose, m', low=-50.0, high=50.0),
        Param('goal_tolerance_m', GOAL_TOLERANCE_M, 'done within this of the goal, m',
              low=0.02, high=2.0),
        Param('method', PLANNER, "'planner' (A* over a local grid, pure pursuit along the "
              "path, bump reflex), 'field' (the potential field with symmetry break, escape and "
              "bump reflex) or 'field2017' (the original's plain field)",
              choices=(PLANNER, FIELD, FIELD2017)),
        Param('attract_gain', field.ATTRACT_GAIN, 'attraction far from the goal',
              low=0.0, high=100.0, low_open=True),
        Param('attract_scale_m', field.ATTRACT_SCALE_M, 'attraction is gain*tanh(d/scale), m',
              low=0.01, high=20.0),
        Param('repel_gain', field.REPEL_GAIN, 'repulsion per unit of 1/clearance',
              low=0.0, high=100.0),
        Param('influence_m', field.INFLUENCE_M, 'obstacle points nearer than this repel, m',
              low=0.3, high=5.0),
        Param('corridor_margin_m', field.CORRIDOR_MARGIN_M, 'field: the corridor to the '
              'goal is the body plus this each side, m', low=0.0, high=1.0),
        Param('ahead_m', field.AHEAD_M, 'field: how far ahead the corridor is checked, m',
              low=0.2, high=5.0),
        Param('memory_s', MEMORY_S, 'obstacle points are remembered this long (fills the '
              "missing beams): field's forces; planner's arc guard and bump reflex, s",
              low=0.0, high=5.0),
        Param('stuck_window_s', field_navigator.WINDOW_S,
              'field: progress is judged over this, s', low=0.5, high=60.0),
        Param('stuck_progress_m', field_navigator.MIN_PROGRESS_M, 'field: less progress than '
              'this over the window is a local minimum, m', low=0.0, high=5.0),
        Param('follow_m', field.FOLLOW_M, 'field: escape keeps the boundary this far, m',
              low=0.2, high=2.0),
        Param('escape_max_s', field_navigator.ESCAPE_MAX_S, 'field: longest escape, s',
              low=1.0, high=300.0),
        Param('cruise_mps', CRUISE_MPS, 'forward speed with the way clear, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS, low_open=True),
        Param('turn_gain', TURN_GAIN, 'turn rate per radian of bearing to the force, 1/s',
              low=0.0, high=20.0, low_open=True),
        Param('max_turn_radps', MAX_TURN_RADPS, 'turn rate limit of the law, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS, low_open=True),
        Param('slow_clearance_m', SLOW_CLEARANCE_M, 'slow down below this clearance ahead, m',
              low=0.05, high=3.0),
        Param('stop_clearance_m', STOP_CLEARANCE_M, 'slowest at this clearance ahead, m',
              low=0.0, high=1.0),
        Param('approach_m', APPROACH_M, 'slow down inside this distance to the goal, m',
              low=0.0, high=5.0),
        Param('backoff_s', BACKOFF_S, 'on a bump, back off this long, s',
              low=0.0, high=5.0),
        Param('backoff_mps', BACKOFF_MPS, '... at this speed, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS),
        Param('bump_turn_s', BUMP_TURN_S, 'then turn away this long, s',
              low=0.0, high=5.0),
        Param('bump_turn_radps', BUMP_TURN_RADPS, '... at this rate, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS),
        Param('bump_stuck_s', BUMP_STUCK_S, 'switches pressed this long through the '
              'reflex are stuck: ignored until they release (0: never), s',
              low=0.0, high=60.0),
        Param('planner_margin_m', MARGIN_M, 'planner: paths keep the body plus at least this '
              'off what the grid holds, m', low=0.0, high=0.5),
        Param('planner_safe_margin_m', SAFE_MARGIN_M, 'planner: ... and this where there is a '
              'way so wide, m', low=0.0, high=0.5),
        Param('lookahead_m', PURSUIT_LOOKAHEAD_M, 'planner: pure pursuit steers for the point '
              'of the path this far ahead, m', low=0.1, high=2.0),
        Param('arc_clearance_m', arc_clearance.WANT_M, 'planner: a pursuit command whose next '
              '%g s of arc come nearer than this to the remembered scan points is steered (a '
              'few arcs beside it, control/arc_clearance.py) and slowed (0: never), m'
              % arc_clearance.HORIZON_S, low=0.0, high=0.3),
        Param('near_memory_s', NEAR_MEMORY_S, 'planner: the arc guard also keeps the points '
              'within %g m of the body this long, s (0: only the last ~memory_s): what the laser '
              'stops seeing up close, a wall end seen edge on or missed by its dropouts'
              % NEAR_M, low=0.0, high=10.0),
        Param('unreachable_s', UNREACHABLE_S, "planner: no way to the goal for this long: stop, "
              "outcome 'unreachable', s", low=0.5, high=60.0),
        Param('scan_match', True, 'planner: correct odometry by matching each scan to the '
              'grid (perception/scan_match.py); false: odometry alone'),
        Param('give_up_s', GIVE_UP_S, "planner: not 0.3 m nearer the goal than ever before for "
              "this long: stop, outcome 'unreachable' (0: never), s", low=0.0, high=3600.0),
    )

    def __init__(self, param_ns='~', overrides=None, **kwargs):
        # set before the base subscribes: a scan may arrive while it is still constructing
        self._plan_lock = threading.Lock()  # one plan at a time; reset() waits for it
        self._running = False               # plans are made only while run() runs
        super(ObstacleAvoid, self).__init__(param_ns, overrides, **kwargs)
        p = self.params
        self.improved = p.method == FIELD
        self.planner = p.method == PLANNER
        self.field = field.PotentialField(
            attract_gain=p.attract_gain, attract_scale_m=p.attract_scale_m,
            repel_gain=p.repel_gain, influence_m=p.influence_m,
            break_symmetry=self.improved, corridor_margin_m=p.corridor_margin_m,
            ahead_m=p.ahead_m)
        self.navigator = field_navigator.FieldNavigator(
            self.field, field_navigator.ProgressMonitor(p.stuck_window_s, p.stuck_progress_m),
            improved=self.improved, follow_m=p.follow_m, escape_max_s=p.escape_max_s)
        self.law = FieldLaw(cruise_mps=p.cruise_mps, turn_gain=p.turn_gain,
                            max_turn_radps=p.max_turn_radps, slow_clearance_m=p.slow_clearance_m,
                            stop_clearance_m=min(p.stop_clearance_m, 0.5 * p.slow_clearance_m),
                            approach_m=p.approach_m)
        self.reflex = BumpReaction(p.backoff_s, p.backoff_mps, p.bump_turn_s, p.bump_turn_radps,
                                   p.bump_stuck_s)
        self.memory = ScanMemory(p.memory_s)
        self.give_up = GiveUpWatch(p.give_up_s, GIVE_UP_PROGRESS_M)
        self.local = self.pursuit = self.tight_pursuit = self.pursuing = self.matcher = None
        self.arc_guard = self.near_memory = None
        self.grid_pub = self.path_pub = None
        if self.planner:
            self.local = LocalPlanner(p.planner_margin_m, p.planner_safe_margin_m)
            self.matcher = ScanMatcher() if p.scan_match else None
            # the pursuits stop at the path's end well within goal_tolerance_m (theirs is 5 cm:
            # a tolerance below that once stopped the robot short and gave the goal up)
            arrive_m = min(PURSUIT_ARRIVE_M, 0.5 * p.goal_tolerance_m)
            self.pursuit = PurePursuit(lookahead_m=p.lookahead_m, max_linear_mps=p.cruise_mps,
                                       max_angular_radps=p.max_turn_radps,
                                       goal_tolerance_m=arrive_m)
            self.tight_pursuit = PurePursuit(
                lookahead_m=min(TIGHT_LOOKAHEAD_M, p.lookahead_m),
                max_linear_mps=TIGHT_SPEED_FRACTION * p.cruise_mps,
                max_angular_radps=p.max_turn_radps, turn_in_place_rad=TIGHT_TURN_IN_PLACE_RAD,
                goal_tolerance_m=arrive_m)
            self.pursuing = self.pursuit            # the one that drove the last step
            self.arc_guard = arc_clearance.ArcClearance(
                neato.ROBOT_RADIUS_M, want_m=p.arc_clearance_m,
                max_angular_radps=p.max_turn_radps) if p.arc_clearance_m > 0.0 else None
            self.near_memory = ScanMemory(p.near_memory_s, max_scans=int(
                math.ceil(p.near_memory_s * NEAR_MEMORY_SCANS_PER_S)) + 1)
            self.grid_pub = self.io.publisher(self.NAME + '/grid', OccupancyGrid)
            self.path_pub = self.io.publisher(self.NAME + '/path', Path)
        self.goal_odom = None
        self._bump_latched = None
        self.reset()

    def reset(self):
        with self._plan_lock:       # never under a plan running on the scan thread
            self._reset()

    def _reset(self):
        super(ObstacleAvoid, self).reset()
        self.goal_odom = None        # fixed again at the next odometry message
        self.navigator.reset()
        self.give_up.reset()
        self.reflex.reset()
        self.memory.reset()
        if self.near_memory is not None:
            self.near_memory.reset()
        self._bump_latched = None
        self.forces = None
        self.mode = field_navigator.FIELD
        self.goal_local = None
        if self.local is not None:
            self.local.reset()
        self.correction = (0.0, 0.0, 0.0)   # planner: map <- odom, by scan matching
        self._scan_msg = None           # planner: (the latest scan read, its pose, its laser's,
                                        # its points in base_link)
        self._planned_msg = None        # ... and the one last planned on
        self._plan_error = None         # why the last plan raised (ends the run), or None
        self._grid_sent_s = None

    # --- callbacks ---------------------------------------------------------------------

    def on_odom(self, msg):
        super(ObstacleAvoid, self).on_odom(msg)
        # getattr: a message may arrive while the base constructor is still running
        if getattr(self, 'goal_odom', None) is None and self.pose is not None:
            self.fix_goal(self.pose)

    def on_scan(self, msg):
        before = self.scan
        super(ObstacleAvoid, self).on_scan(msg)
        if self.scan is not before and getattr(self, 'planner', False):
            # read: into the planner's grid with the pose it was seen from and its laser's
            # pose (one tuple: callbacks are threads), and planned on here, off the control
            # loop; stored and planned under the lock, so that step() never takes it up
            with self._plan_lock:
                self._scan_msg = (msg, self.seen_from(), self.scan_laser_pose, self.scan.xy)
                if self._running:
                    self._plan_guarded(self.io.now_s())

    def run(self, preempt=None):
        self._running = True
        try:
            return super(ObstacleAvoid, self).run(preempt)
        finally:
            self._running = False

    def on_bump_pressed(self):
        self._bump_latched = self.bump    # acted on in step(), on the control thread

    def fix_goal(self, pose):
        """Put the goal in odom, (goal_x, goal_y) in the frame of pose."""
        self.goal_odom = to_parent(pose, (self.params.goal_x, self.params.goal_y))

    # --- the behaviour -------------------------------------------------------------------

    def located(self):
        """The robot's pose in the goal's frame: odometry, corrected by scan matching with
        'planner' (the goal was fixed in odom when the correction was none)."""
        if self.pose is None:
            return None
        return compose(self.correction, self.pose)

    def step(self, now_s):
        if self.goal_odom is None:
            self.fix_goal(self.pose)
        if self.planner and self._scan_msg is not self._planned_msg:
            # a scan on_scan could not plan on (read before run() began, or before the goal
            # was fixed at the first odometry): planned on here
            self.plan_on_scan(now_s, wait=False)
        if self._plan_error is not None:
            rospy.logerr('%s: stopped: the planner failed: %s' % (self.NAME, self._plan_error))
            return ABORTED
        pose = self.located()
        goal_dist = distance(pose, self.goal_odom)
        if goal_dist <= self.params.goal_tolerance_m:
            return DONE
        self.goal_local = np.array(to_local(pose, self.goal_odom))
        points = self.obstacle_points(now_s)
        if self.planner:
            no_path_s = self.local.no_path_s(now_s)
            goal = to_parent(self.odom_of(), self.goal_odom)        # for the log, in odom
            if no_path_s >= self.params.unreachable_s:
                self.mode = UNREACHABLE
                rospy.logwarn('%s: no way to the goal (%.2f, %.2f) in odom: every plan for %.1f '
                              's found none (enclosed, or in an obstacle\'s inflation); stopped'
                              % (self.NAME, goal[0], goal[1], no_path_s))
                return UNREACHABLE
            if self.give_up.update(now_s, goal_dist):
                self.mode = UNREACHABLE
                rospy.logwarn('%s: no way to the goal (%.2f, %.2f) in odom found: %.1f s without '
                              'coming %.1f m nearer to it than before, every way the grid '
                              'offered closed as it was seen; stopped'
                              % (self.NAME, goal[0], goal[1], self.params.give_up_s,
                                 GIVE_UP_PROGRESS_M))
                return UNREACHABLE
        if self.improved or self.planner:
            cmd = self.bump_reflex(now_s, points)
            if cmd is not None:
                return cmd
        if self.planner:
            return self.follow_path(points)
        state = self.navigator.update(now_s, points, self.goal_local)
        self.forces, self.mode = state.forces, state.mode
        clearance = field.clearance_ahead(points, state.forces.total)
        return self.law.compute(state.forces.total, clearance, goal_dist)

    def bump_reflex(self, now_s, points):
        """The reflex's (v, w) while it acts on a pressed bump switch, else None."""
        bump, self._bump_latched = self._bump_latched, None
        if bump is None and neato.any_pressed(self.bump):
            bump = self.bump
        if bump is not None:
            self.reflex.trigger(now_s, bump, field.free_side(points, (1.0, 0.0)))
        self.watch_stuck_switches(now_s, self.reflex)
        cmd = self.reflex.command(now_s)
        if cmd is not None and cmd[0] < 0.0 and \
                rear_clearance(points, neato.ROBOT_RADIUS_M) < REAR_MARGIN_M:
            cmd = (0.0, cmd[1])      # something behind: no backing into it
        if cmd is not None:
            self.mode = 'bump'
            self.navigator.monitor.reset()
        return cmd

    # --- method 'planner' ----------------------------------------------------------------

    def plan_on_scan(self, now_s, wait=True):
        """Once a scan: the scan into the local grid, then one plan to the goal.

        The grid takes the scan as seen from the pose at its stamp, through the laser pose
        the scan was read with; the plan starts where the robot is now (control/local_planner).
        At most one plan a scan. Called by on_scan; with wait=False (from step()) it returns at
        once if a plan is under way on the scan thread."""
        if not self._plan_lock.acquire(wait):
            return
        try:
            self._plan_guarded(now_s)
        finally:
            self._plan_lock.release()

    def _plan_guarded(self, now_s):
        """_plan_latest, its exception kept for step() to end the run with: on rospy's
        subscriber thread an exception would only be logged, and the robot drive on along
        its last path."""
        try:
            self._plan_latest(now_s)
        except Exception as err:        # a bug in the planner: stop, never drive blind
            self._plan_error = '%s: %s' % (type(err).__name__, err)

    def _plan_latest(self, now_s):
        latest = self._scan_msg
        if latest is None or latest is self._planned_msg or self.goal_odom is None:
            return
        self._planned_msg = latest
        msg, seen_from, laser_pose, points_base = latest
        if seen_from is None:           # the scan came before the first odometry message
            seen_from = self.pose
        if seen_from is None:
            return
        seen_from, correction = self.match_scan(seen_from, points_base)
        self.local.add_scan(seen_from, laser_pose, msg.ranges, msg.angle_min,
                            msg.angle_increment, msg.range_max, msg.range_min)
        self.local.replan(now_s, compose(correction, self.pose), self.goal_odom)
        # the new correction only with the new path: step() reads the two together
        self.correction = correction
        self.publish_plan(now_s)

    def match_scan(self, seen_from_odom, points_base):
        """(the pose the scan was seen from in the goal's frame, the correction that puts it
        there): odometry's, corrected by the match of the scan to the grid so far
        (perception/scan_match.py). Without ~scan_match, or with no match, the correction so
        far."""
        located = compose(self.correction, seen_from_odom)
        if self.matcher is None or points_base is None:
            return located, self.correction
        grid = self.local.grid
        refined = self.matcher.refine(grid.distance_to_occupied(), grid.world_to_cell,
                                      grid.resolution_m, located, points_base)
        if not np.all(np.isfinite(refined)):
            return located, self.correction
        return refined, compose(refined, inverse(seen_from_odom))

    def follow_path(self, points):
        """(v, w) along the kept path by pure pursuit; no path (none yet, or the last one
        blocked and no new one found): stand still. With ~arc_clearance_m, the pursuit's
        command is steered off what the points (base_link) show within it.

        Pursuit directly, not the field drawn to the pursuit's point: on the evaluator's
        obstacle scenes the field's repulsion (a mean over the remembered points, so a wall
        outweighs a table leg) pushed the robot off the path, toward what it was planned to
        keep clear of. On 72 tuning scenes (the evaluator's obstacle families, seed 5, 24
        each) the field drawn to the pursuit's point reached 65, pursuit alone 71."""
        path = self.local.path_xy
        if path is None:
            self.mode = NO_PATH
            return 0.0, 0.0
        self.mode = PURSUIT
        pose = self.located()
        tight = self.local.clearance_m(pose) < TIGHT_CLEARANCE_M
        self.pursuing = self.tight_pursuit if tight else self.pursuit
        cmd = self.pursuing.compute(path, pose)
        if self.arc_guard is not None:
            cmd = self.arc_guard.compute(self.guarded_points(points), *cmd)
        return cmd

    def guarded_points(self, points):
        """What the arc guard steers off: points (the last ~memory_s of scans), and the points
        of the last ~near_memory_s that are within NEAR_M of the body. Up close the laser
        stops seeing what it saw from further off: a thin wall's end edge on (few or no
        returns at that incidence), a table leg in a run of dropped beams. In a cluttered
        scene (the evaluator's clutter_129 of seed 3) a door's jamb was in one scan, out of
        the memory a second later, and the guard, seeing open space, drove the body to
        0.011 m of it."""
        if self.near_memory is None or self.near_memory.window_s <= 0.0:
            return points
        # the stamp and its pose before the points: on_scan (another thread) stores the
        # points first, so these may be a scan newer than the stamp (added again under its
        # own), never older points under a newer stamp and pose
        stamp_s, seen_from = self.scan_time_s, self.seen_from()
        xy = self.scan.xy       # what is near now or soon: the rest would only cost time
        soon = np.hypot(xy[:, 0], xy[:, 1]) <= neato.ROBOT_RADIUS_M + NEAR_M + NEAR_KEEP_M
        self.near_memory.add(stamp_s, seen_from, xy[soon])
        older = self.near_memory.points(self.io.now_s(), self.pose)
        if not len(older):
            return points
        near = np.hypot(older[:, 0], older[:, 1]) <= neato.ROBOT_RADIUS_M + NEAR_M
        return np.vstack((np.asarray(points, dtype=float).reshape(-1, 2), older[near]))

    def publish_plan(self, now_s):
        """The path at every plan and the grid at most every GRID_PERIOD_S, for rviz."""
        stamp = rospy.Time.from_sec(max(now_s, 0.0))
        if self.path_pub is not None:
            path = self.local.path_xy
            self.path_pub.publish(path_message(
                None if path is None else to_parent_array(self.odom_of(), path), stamp))
        if self.grid_pub is not None and (self._grid_sent_s is None or now_s < self._grid_sent_s
                                          or now_s - self._grid_sent_s >= GRID_PERIOD_S):
            self._grid_sent_s = now_s
            self.grid_pub.publish(grid_message(self.local.grid, stamp, self.odom_of()))

    def obstacle_points(self, now_s):
        """The obstacle points in base_link: the latest scan (field2017) or the memory (others)."""
        if self.params.method == FIELD2017:
            return self.scan.xy
        return self.points_now(now_s, self.memory)

    def odom_of(self):
        """The goal's frame seen in odom (the inverse of the scan-match correction): what is
        drawn for rviz in odom is moved by it, so that it lies over the odometry's scans."""
        return inverse(self.correction)

    def draw(self):
        out = []
        if self.goal_odom is not None:
            out.append(markers.sphere(self.NAME, 0, neato.ODOM_FRAME,
                                      to_parent(self.odom_of(), self.goal_odom), 'green',
                                      GOAL_MARKER_M))
        if self.planner:            # the pursued point (the path itself is on .../path)
            if self.pursuing.lookahead_xy is not None:
                out.append(markers.sphere(self.NAME, 5, neato.ODOM_FRAME,
                                          to_parent(self.odom_of(), self.pursuing.lookahead_xy),
                                          'yellow', LOOKAHEAD_MARKER_M))
            else:
                out.append(markers.delete(self.NAME, 5, neato.ODOM_FRAME))
        if self.forces is not None:
            for i, (vec, color) in enumerate(((self.forces.attractive, 'green'),
                                              (self.forces.repulsive, 'red'),
                                              (self.forces.total, 'blue')), start=1):
                out.append(markers.arrow(self.NAME, i, neato.BASE_FRAME, (0.0, 0.0),
                                         (ARROW_M_PER_FORCE * vec[0], ARROW_M_PER_FORCE * vec[1]),
                                         color))
            out.append(markers.text(self.NAME, 4, neato.BASE_FRAME, (0.0, 0.0), self.mode))
        return out


def grid_message(grid, stamp=None, odom_of=(0.0, 0.0, 0.0)):
    """nav_msgs/OccupancyGrid of a LocalGrid, in odom, as the planner reads it: 100 occupied,
    0 free, -1 unknown (never seen, or seen both ways; the planner takes it as free).
    odom_of: the grid's frame seen in odom (the scan-match correction's inverse), which the
    grid's origin pose carries.

    The grid's arrays are indexed [ix, iy]; OccupancyGrid's data runs row by row (x fastest),
    hence the transpose."""
    msg = OccupancyGrid()
    msg.header.frame_id = neato.ODOM_FRAME
    if stamp is not None:
        msg.header.stamp = stamp
    msg.info.resolution = grid.resolution_m
    msg.info.width = msg.info.height = grid.n
    corner = grid.origin_cell * grid.resolution_m
    origin = compose(odom_of, (float(corner[0]), float(corner[1]), 0.0))
    msg.info.origin.position.x, msg.info.origin.position.y = origin.x, origin.y
    q = msg.info.origin.orientation
    q.x, q.y, q.z, q.w = quaternion_from_yaw(origin.yaw)
    values = np.full(grid.logodds.shape, GRID_UNKNOWN, dtype=np.int8)
    values[grid.free()] = GRID_FREE
    values[grid.occupied()] = GRID_OCCUPIED
    msg.data = values.T.ravel().tolist()
    return msg


def path_message(path_xy, stamp=None):
    """nav_msgs/Path of (N, 2) odom points (empty for None: rviz clears the old one)."""
    msg = Path()
    msg.header.frame_id = neato.ODOM_FRAME
    if stamp is not None:
        msg.header.stamp = stamp
    for x, y in ([] if path_xy is None else np.asarray(path_xy, dtype=float).reshape(-1, 2)):
        pose = PoseStamped()
        pose.header = msg.header
        pose.pose.position.x, pose.pose.position.y = float(x), float(y)
        pose.pose.orientation.w = 1.0
        msg.poses.append(pose)
    return msg


def main():
    from warmup_project.controllers.base import run_node
    run_node(ObstacleAvoid, 'obstacle_avoid')
