"""ObstacleAvoid: drive to a goal through obstacles on a potential field.

The goal is given relative to the robot's start (~goal_x ahead, ~goal_y to the left, in the
start pose's frame) and fixed in odom at the first odometry message after construction or
reset(). Each step: the obstacle points and the goal, in base_link, go through
perception.field (attraction + repulsion; with method 'improved' the points of the last
~memory_s of scans, the dead-ahead steering onto a free corridor and the local-minimum
escape), and control.field_law turns the force into (v, w). A pressed bump switch starts
the reflex of control.field_law.BumpReaction (back off, into free space only, then turn away;
switches that stay pressed ~bump_stuck_s through it are stuck, and are ignored, with a
warning, until they release); with method 'baseline'
(the original's plain field, on the latest scan alone) there is no reflex. step() returns 'done'
within ~goal_tolerance_m of the goal.

Markers on obstacle_avoid/markers: the goal (sphere, odom), and the attractive (green),
repulsive (red) and summed (blue) forces as arrows from the robot (base_link).
"""

import numpy as np
import rospy

from warmup_project import markers, neato
from warmup_project.control.clearance import BACKOFF_REAR_MARGIN_M, rear_clearance
from warmup_project.control.field_law import (
    APPROACH_M, BACKOFF_MPS, BACKOFF_S, BUMP_STUCK_S, BUMP_TURN_RADPS, BUMP_TURN_S, CRUISE_MPS,
    MAX_TURN_RADPS, SLOW_CLEARANCE_M, STOP_CLEARANCE_M, TURN_GAIN, BumpReaction, FieldLaw)
from warmup_project.controllers.base import DONE, WARN_PERIOD_S, Controller
from warmup_project.geometry import distance, to_local, to_parent
from warmup_project.params import Param
from warmup_project.perception import field
from warmup_project.perception.scan_memory import MEMORY_S, ScanMemory

IMPROVED, BASELINE = 'improved', 'baseline'
# The obstacles world's goal, relative to the robot's start (worlds/obstacles.yaml)
DEFAULT_GOAL_X_M = 3.5
DEFAULT_GOAL_Y_M = 0.0
# done this near the goal by odometry: odometry drifts up to ~0.1 m over the obstacles world,
# so the true miss stays within 0.2 m
GOAL_TOLERANCE_M = 0.1
REAR_MARGIN_M = BACKOFF_REAR_MARGIN_M    # the reflex backs off only with this much free behind
ARROW_M_PER_FORCE = 0.5        # marker arrows: metres of arrow per unit of force
GOAL_MARKER_M = 0.2


class ObstacleAvoid(Controller):
    NAME = 'obstacle_avoid'
    NEEDS = ('odom', 'scan')
    PARAMS = (
        Param('goal_x', DEFAULT_GOAL_X_M, 'goal ahead of the start pose, m', low=-50.0, high=50.0),
        Param('goal_y', DEFAULT_GOAL_Y_M, 'goal left of the start pose, m', low=-50.0, high=50.0),
        Param('goal_tolerance_m', GOAL_TOLERANCE_M, 'done within this of the goal, m',
              low=0.02, high=2.0),
        Param('method', IMPROVED, "'improved' (symmetry break, escape, bump reflex) or "
              "'baseline' (the original's plain field)", choices=(IMPROVED, BASELINE)),
        Param('attract_gain', field.ATTRACT_GAIN, 'attraction far from the goal',
              low=0.0, high=100.0, low_open=True),
        Param('attract_scale_m', field.ATTRACT_SCALE_M, 'attraction is gain*tanh(d/scale), m',
              low=0.01, high=20.0),
        Param('repel_gain', field.REPEL_GAIN, 'repulsion per unit of 1/clearance',
              low=0.0, high=100.0),
        Param('influence_m', field.INFLUENCE_M, 'obstacle points nearer than this repel, m',
              low=0.3, high=5.0),
        Param('corridor_margin_m', field.CORRIDOR_MARGIN_M, 'improved: the corridor to the '
              'goal is the body plus this each side, m', low=0.0, high=1.0),
        Param('ahead_m', field.AHEAD_M, 'improved: how far ahead the corridor is checked, m',
              low=0.2, high=5.0),
        Param('memory_s', MEMORY_S, 'improved: obstacle points are remembered this long '
              '(fills the missing beams), s', low=0.0, high=5.0),
        Param('stuck_window_s', field.WINDOW_S, 'improved: progress is judged over this, s',
              low=0.5, high=60.0),
        Param('stuck_progress_m', field.MIN_PROGRESS_M, 'improved: less progress than this over '
              'the window is a local minimum, m', low=0.0, high=5.0),
        Param('follow_m', field.FOLLOW_M, 'improved: escape keeps the boundary this far, m',
              low=0.2, high=2.0),
        Param('escape_max_s', field.ESCAPE_MAX_S, 'improved: longest escape, s',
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
        Param('backoff_s', BACKOFF_S, 'improved: on a bump, back off this long, s',
              low=0.0, high=5.0),
        Param('backoff_mps', BACKOFF_MPS, 'improved: ... at this speed, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS),
        Param('bump_turn_s', BUMP_TURN_S, 'improved: then turn away this long, s',
              low=0.0, high=5.0),
        Param('bump_turn_radps', BUMP_TURN_RADPS, 'improved: ... at this rate, rad/s',
              low=0.0, high=neato.MAX_ANGULAR_RADPS),
        Param('bump_stuck_s', BUMP_STUCK_S, 'improved: switches pressed this long through the '
              'reflex are stuck: ignored until they release (0: never), s',
              low=0.0, high=60.0),
    )

    def __init__(self, param_ns='~', overrides=None, **kwargs):
        super(ObstacleAvoid, self).__init__(param_ns, overrides, **kwargs)
        p = self.params
        self.improved = p.method == IMPROVED
        self.field = field.PotentialField(
            attract_gain=p.attract_gain, attract_scale_m=p.attract_scale_m,
            repel_gain=p.repel_gain, influence_m=p.influence_m,
            break_symmetry=self.improved, corridor_margin_m=p.corridor_margin_m,
            ahead_m=p.ahead_m)
        self.navigator = field.FieldNavigator(
            self.field, field.ProgressMonitor(p.stuck_window_s, p.stuck_progress_m),
            improved=self.improved, follow_m=p.follow_m, escape_max_s=p.escape_max_s)
        self.law = FieldLaw(cruise_mps=p.cruise_mps, turn_gain=p.turn_gain,
                            max_turn_radps=p.max_turn_radps, slow_clearance_m=p.slow_clearance_m,
                            stop_clearance_m=min(p.stop_clearance_m, 0.5 * p.slow_clearance_m),
                            approach_m=p.approach_m)
        self.reflex = BumpReaction(p.backoff_s, p.backoff_mps, p.bump_turn_s, p.bump_turn_radps,
                                   p.bump_stuck_s)
        self.memory = ScanMemory(p.memory_s)
        self.goal_odom = None
        self._bump_latched = None
        self.reset()

    def reset(self):
        super(ObstacleAvoid, self).reset()
        self.goal_odom = None        # fixed again at the next odometry message
        self.navigator.reset()
        self.reflex.reset()
        self.memory.reset()
        self._bump_latched = None
        self.forces = None
        self.mode = field.FIELD
        self.goal_local = None

    # --- callbacks ---------------------------------------------------------------------

    def on_odom(self, msg):
        super(ObstacleAvoid, self).on_odom(msg)
        # getattr: a message may arrive while the base constructor is still running
        if getattr(self, 'goal_odom', None) is None and self.pose is not None:
            self.fix_goal(self.pose)

    def on_bump_pressed(self):
        self._bump_latched = self.bump    # acted on in step(), on the control thread

    def fix_goal(self, pose):
        """Put the goal in odom, (goal_x, goal_y) in the frame of pose."""
        self.goal_odom = to_parent(pose, (self.params.goal_x, self.params.goal_y))

    # --- the behaviour -------------------------------------------------------------------

    def step(self, now_s):
        if self.goal_odom is None:
            self.fix_goal(self.pose)
        goal_dist = distance(self.pose, self.goal_odom)
        if goal_dist <= self.params.goal_tolerance_m:
            return DONE
        self.goal_local = np.array(to_local(self.pose, self.goal_odom))
        points = self.obstacle_points(now_s)
        if self.improved:
            bump, self._bump_latched = self._bump_latched, None
            if bump is None and neato.any_pressed(self.bump):
                bump = self.bump
            if bump is not None:
                self.reflex.trigger(now_s, bump, field.free_side(points, (1.0, 0.0)))
            if not neato.any_pressed(self.bump):
                self.reflex.release()
            elif self.reflex.stuck(now_s):
                rospy.logwarn_throttle(WARN_PERIOD_S, '%s: the bump switches %s have read pressed '
                                       'for %.1f s, through backing off and turning: taken as '
                                       'stuck and ignored until they release' % (
                                           self.NAME, neato.pressed_names(self.bump),
                                           now_s - self.reflex.pressed_since_s))
            cmd = self.reflex.command(now_s)
            if cmd is not None and cmd[0] < 0.0 and \
                    rear_clearance(points, neato.ROBOT_RADIUS_M) < REAR_MARGIN_M:
                cmd = (0.0, cmd[1])      # something behind: no backing into it
            if cmd is not None:
                self.mode = 'bump'
                self.navigator.monitor.reset()
                return cmd
        state = self.navigator.update(now_s, points, self.goal_local)
        self.forces, self.mode = state.forces, state.mode
        clearance = field.clearance_ahead(points, state.forces.total)
        return self.law.compute(state.forces.total, clearance, goal_dist)

    def obstacle_points(self, now_s):
        """The obstacle points in base_link: the latest scan (baseline) or the memory (improved)."""
        if not self.improved:
            return self.scan.xy
        return self.points_now(now_s, self.memory)

    def draw(self):
        out = []
        if self.goal_odom is not None:
            out.append(markers.sphere(self.NAME, 0, neato.ODOM_FRAME, self.goal_odom, 'green',
                                      GOAL_MARKER_M))
        if self.forces is not None:
            for i, (vec, color) in enumerate(((self.forces.attractive, 'green'),
                                              (self.forces.repulsive, 'red'),
                                              (self.forces.total, 'blue')), start=1):
                out.append(markers.arrow(self.NAME, i, neato.BASE_FRAME, (0.0, 0.0),
                                         (ARROW_M_PER_FORCE * vec[0], ARROW_M_PER_FORCE * vec[1]),
                                         color))
            out.append(markers.text(self.NAME, 4, neato.BASE_FRAME, (0.0, 0.0), self.mode))
        return out


def main():
    from warmup_project.controllers.base import run_node
    run_node(ObstacleAvoid, 'obstacle_avoid')
