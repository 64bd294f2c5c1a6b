"""WallFollow: drive along the nearest wall at ~distance_m, round inside and outside corners.

Perception: the returns of the last ~memory_s of scans, moved by odometry to where the
robot is now (perception/scan_memory.py). One scan holds a fifth to a half of the beams,
in runs, so one scan's few returns beside a corner say little.

Two methods (~method):
  contour (default, control/wall_contour.py): the robot keeps distance_m from the nearest
      surface on its side, whatever it is: pure pursuit of a point pursuit_m ahead on the
      level set of the returns' distance field. Inside, outside and acute corners, short
      walls and an obstacle near a wall (round it when the robot cannot pass) need no
      states. Its figures on fresh random rooms: doc/results.md.
  corners (control/wall_law.py, perception/wall.py): the wall on the side fitted by RANSAC
      and total least squares, a PD-style law on its distance and angle, and a state
      machine for inside and outside corners. It loses the wall at acute corners and round
      obstacles near a wall; kept for comparison.

Params (private, with defaults; the Controller base adds rate_hz, stale_s and the limits;
(corners) marks those only that method reads):
  method ('contour')          'contour' or 'corners'
  distance_m (0.5)            distance to keep from the wall, m
  side ('auto')               'left', 'right', or 'auto' = the side of the nearest wall at start
  linear_mps (0.2)            cruising speed, m/s
  kp_dist (4.0)               turn rate per metre of distance error, rad/s/m (corners)
  kp_angle (2.0)              turn rate per radian of angle error, rad/s/rad (corners)
  max_dist_error_m (0.25)     the distance error is clamped to this, m
  look_ahead_m (0.65)         a wall ahead nearer than this is an inside corner, m (corners)
  clear_margin_m (0.2)        (corners) the way is clear again beyond look_ahead_m + this, m
  corner_turn_radps (1.0)     turn rate at an inside corner (contour: on the spot), rad/s
  pursuit_m (0.3)             contour: the point pursued is this far ahead on the level set, m
  corner_linear_mps (0.1)     top speed while turning at an inside corner, m/s (corners)
  exit_angle_rad (0.14)       (corners) a wall this parallel ends a corner (or 30 deg past), rad
  exit_ahead_m (0.3)          (corners) ...after an outside corner it runs this far ahead, m
  pass_m (0.0)                drive this far past the wall's end before circling it, m (corners)
  neighbourhood_m (0.8)       (corners) returns this near the nearest one make the fit, m
  inlier_m (0.03)             a return this close to the line is on it, m (corners)
  min_inliers (6)             fewer returns on a line: no wall (corners)
  max_range_m (3.0)           returns farther than this are ignored, m
  memory_s (1.0)              the returns of this long of scans are used, s (0: the latest
                              scan only; the corners method was tuned at 0.5)
  strip_margin_m (0.05)       (corners) the strip ahead: robot radius plus this each side, m
  front_half_angle_rad (0.6)  (corners) where a wall across the heading is sought, rad
  backoff_s (0.5)             on a bump, back off this long, s (a switch still pressed
                              control.bump_reaction.BUMP_STUCK_S after its first press is
                              taken as stuck, with a warning, and ignored until it releases)
  backoff_mps (0.1)           ...at this speed, m/s

Markers on wall_follow/markers: contour: the nearest surface point, the point pursued and
the distance; corners: the fitted wall line, the nearest point, the wall ahead, the outside
corner being circled, the state.
"""
import math

import rospy

from warmup_project import markers, neato
from warmup_project.control.bump_reaction import BUMP_STUCK_S, BumpReaction
from warmup_project.control.clearance import BACKOFF_REAR_MARGIN_M, rear_clearance
from warmup_project.control import wall_contour, wall_law
from warmup_project.controllers.base import Controller, run_node
from warmup_project.params import Param
from warmup_project.perception import wall as wallp
from warmup_project.perception.scan_memory import ScanMemory

SIDES = ('auto', wallp.LEFT, wallp.RIGHT)
CORNERS, CONTOUR = 'corners', 'contour'
METHODS = (CONTOUR, CORNERS)
MARKER_NS = 'wall_follow'
STATE_TEXT_XY = (0.0, 0.0)


class WallFollow(Controller):
    NAME = 'wall_follow'
    NEEDS = ('odom', 'scan')
    PARAMS = (
        Param('method', CONTOUR, 'contour: keep the nearest surface on the side at '
              'distance_m (control/wall_contour.py); corners: the wall law and its corner '
              'states (control/wall_law.py)', choices=METHODS),
        Param('distance_m', wall_law.DEFAULT_DISTANCE_M, 'distance to keep from the wall, m',
              low=neato.MIN_VISIBLE_RANGE_M + 0.05, high=2.0),
        Param('side', 'auto', "side of the wall: left, right, or auto (the nearest at start)",
              choices=SIDES),
        Param('linear_mps', wall_law.DEFAULT_LINEAR_MPS, 'cruising speed, m/s',
              low=0.0, high=neato.MAX_LINEAR_MPS, low_open=True),
        Param('kp_dist', wall_law.DEFAULT_KP_DIST, 'turn rate per m of distance error',
              low=0.0, high=50.0),
        Param('kp_angle', wall_law.DEFAULT_KP_ANGLE, 'turn rate per rad of angle error',
              low=0.0, high=20.0),
        Param('max_dist_error_m', wall_law.DEFAULT_MAX_DIST_ERROR_M,
              'distance error clamp, m', low=0.01, high=2.0),
        Param('look_ahead_m', wall_law.DEFAULT_LOOK_AHEAD_M,
              'a wall ahead nearer than this is an inside corner, m', low=0.2, high=3.0),
        Param('clear_margin_m', wall_law.DEFAULT_CLEAR_MARGIN_M,
              'the way is clear beyond look_ahead_m + this, m', low=0.0, high=2.0),
        Param('corner_turn_radps', wall_law.DEFAULT_CORNER_TURN_RADPS,
              'turn rate at an inside corner, rad/s', low=0.1, high=neato.MAX_ANGULAR_RADPS),
        Param('corner_linear_mps', wall_law.DEFAULT_CORNER_LINEAR_MPS,
              'top speed turning at an inside corner, m/s', low=0.0, high=neato.MAX_LINEAR_MPS),
        Param('exit_angle_rad', round(wall_law.DEFAULT_EXIT_ANGLE_RAD, 3),
              'a wall this parallel ends a corner, rad', low=0.02, high=1.0),
        Param('exit_ahead_m', wall_law.DEFAULT_EXIT_AHEAD_M,
              'after an outside corner the new wall must run this far ahead, m',
              low=0.0, high=2.0),
        Param('pass_m', wall_law.DEFAULT_PASS_M,
              "drive this far past the wall's end before circling it, m", low=-0.5, high=1.0),
        Param('pursuit_m', wall_contour.DEFAULT_LOOKAHEAD_M,
              'contour: the point pursued is this far ahead on the level set, m',
              low=0.05, high=2.0),
        Param('neighbourhood_m', wallp.DEFAULT_NEIGHBOURHOOD_M,
              'returns this close to the nearest one take part in the fit, m', low=0.1, high=3.0),
        Param('inlier_m', wallp.DEFAULT_INLIER_M, 'a return this close to the line is on it, m',
              low=0.005, high=0.3),
        Param('min_inliers', wallp.DEFAULT_MIN_INLIERS, 'fewer returns on a line: no wall',
              low=2, high=100),
        Param('max_range_m', wallp.DEFAULT_MAX_RANGE_M, 'returns farther are ignored, m',
              low=0.5, high=neato.SCAN_RANGE_MAX_M),
        Param('memory_s', wall_contour.DEFAULT_MEMORY_S,
              'the returns of this long of scans are used, s',
              low=0.0, high=2.0),
        Param('strip_margin_m', 0.05, "the strip ahead: robot radius plus this each side, m",
              low=0.0, high=0.5),
        Param('front_half_angle_rad', wallp.DEFAULT_AHEAD_SECTOR_RAD,
              'half-width of the sector where a wall across the heading is sought, rad',
              low=0.1, high=1.5),
        Param('backoff_s', 0.5, 'on a bump, back off this long, s', low=0.0, high=5.0),
        Param('backoff_mps', 0.1, 'back-off speed, m/s', low=0.0, high=neato.MAX_LINEAR_MPS),
    )

    def __init__(self, param_ns='~', overrides=None, **kwargs):
        super(WallFollow, self).__init__(param_ns, overrides, **kwargs)
        p = self.params
        self.finder = wallp.WallFinder(neighbourhood_m=p.neighbourhood_m, inlier_m=p.inlier_m,
                                       min_inliers=p.min_inliers, max_range_m=p.max_range_m)
        self.law = wall_law.WallLaw(distance_m=p.distance_m, linear_mps=p.linear_mps,
                                    kp_dist=p.kp_dist, kp_angle=p.kp_angle,
                                    max_dist_error_m=p.max_dist_error_m)
        self.half_width_m = neato.ROBOT_RADIUS_M + p.strip_margin_m
        self.memory = ScanMemory(window_s=p.memory_s)
        self.machine = None         # built once the side is known
        self.contour = None         # the contour method's follower, built with the machine
        self.last_contour = None    # its latest Contour (for draw())
        self.side = None
        self.wall = None            # the followed wall now, base_link (for draw())
        self.front_wall = None
        self.ahead_m = float('inf')
        # the shared reflex, backing off only (the wall law turns away from the wall itself)
        self.reflex = BumpReaction(p.backoff_s, p.backoff_mps, turn_s=0.0, turn_radps=0.0,
                                   stuck_s=BUMP_STUCK_S)
        self.reset()

    def reset(self):
        super(WallFollow, self).reset()
        self.side = None if self.params.side == 'auto' else self.params.side
        self.machine = self._machine(self.side) if self.side else None
        self.contour = self._contour(self.side) if self.side else None
        self.wall = self.front_wall = self.last_contour = None
        self.reflex.reset()
        self.memory.reset()

    def _machine(self, side):
        p = self.params
        return wall_law.WallFollowMachine(
            wallp.SIDE_SIGN[side], self.law, look_ahead_m=p.look_ahead_m,
            clear_margin_m=p.clear_margin_m, corner_turn_radps=p.corner_turn_radps,
            corner_linear_mps=p.corner_linear_mps, exit_angle_rad=p.exit_angle_rad,
            exit_ahead_m=p.exit_ahead_m, pass_m=p.pass_m)

    def _contour(self, side):
        p, law = self.params, self.law
        return wall_contour.ContourFollower(
            wallp.SIDE_SIGN[side], p.distance_m, p.linear_mps,
            p.max_dist_error_m, law.slow_angle_rad, law.min_speed_fraction, p.max_range_m,
            lookahead_m=p.pursuit_m, max_turn_radps=p.corner_turn_radps)

    # --- callbacks ----------------------------------------------------------------------

    def on_bump_pressed(self):
        if self.params.backoff_s > 0.0:
            self.reflex.trigger(self.io.now_s(), self.bump)

    # --- the behaviour --------------------------------------------------------------------

    def choose_side(self, xy):
        """The side of the nearest wall, or None when no wall is seen."""
        nearest = self.finder.compute(xy)
        if nearest is None:
            return None
        return wallp.LEFT if nearest.foot_xy[1] > 0.0 else wallp.RIGHT

    def step(self, now_s):
        xy = self.points_now(now_s, self.memory)
        # a switch that stays pressed through the back-offs is stuck: backing off on and on
        # would take the robot away from its wall for good; it follows by the laser
        self.watch_stuck_switches(now_s, self.reflex)
        backing = self.reflex.command(now_s)
        if backing is not None:
            # back off only into free space: a stuck switch would otherwise back the
            # robot into whatever is behind it (the Neato has no rear switch)
            if rear_clearance(xy, neato.ROBOT_RADIUS_M) < BACKOFF_REAR_MARGIN_M:
                return 0.0, 0.0
            return backing
        if self.side is None:
            self.side = self.choose_side(xy)
            if self.side is None:
                self.ahead_m = wallp.free_ahead_m(xy, self.half_width_m)
                if self.ahead_m < self.params.look_ahead_m:
                    return 0.0, self.params.corner_turn_radps   # a wall will come into view
                return self.params.linear_mps, 0.0
            rospy.loginfo('%s: following the wall on the %s' % (self.NAME, self.side))
            self.machine = self._machine(self.side)
            self.contour = self._contour(self.side)
        if self.params.method == CONTOUR:
            return self._contour_step(xy)
        view = wallp.look(self.finder, xy, self.side, self.half_width_m,
                          self.params.front_half_angle_rad)
        self.wall, self.ahead_m, self.front_wall = view.side_wall, view.ahead_m, view.front_wall
        before, spins = self.machine.state, self.machine.spins
        cmd = self.machine.step(self.pose, self.wall, self.ahead_m, view.across)
        if self.machine.spins != spins:
            rospy.logwarn('%s: turned a full turn in an inside corner without seeing its end '
                          '(no wall beside about distance_m, and no way ahead); turning on'
                          % self.NAME)
        if self.machine.state != before:
            rospy.loginfo('%s: %s -> %s at (%.2f, %.2f, %.0f deg) odom' % (
                self.NAME, before, self.machine.state, self.pose.x, self.pose.y,
                math.degrees(self.pose.yaw)))
        return cmd

    def _contour_step(self, xy):
        got = self.contour.compute(xy)
        self.last_contour = got
        if got is None:         # nothing in range: straight on until a surface is seen
            return self.params.linear_mps, 0.0
        return got.v, got.w

    def draw(self):
        if self.params.method == CONTOUR:
            return self._draw_contour()
        out = []
        base = neato.BASE_FRAME
        if self.wall is not None:
            out.append(markers.line_strip(MARKER_NS, 0, base, [self.wall.start_xy,
                                                               self.wall.end_xy], color='cyan'))
            out.append(markers.sphere(MARKER_NS, 1, base, self.wall.nearest_xy, color='yellow',
                                      diameter_m=0.1))
        else:
            out += [markers.delete(MARKER_NS, 0, base), markers.delete(MARKER_NS, 1, base)]
        if self.front_wall is not None and math.isfinite(self.ahead_m):
            out.append(markers.line_strip(MARKER_NS, 2, base, [self.front_wall.start_xy,
                                                               self.front_wall.end_xy],
                                          color='orange'))
        else:
            out.append(markers.delete(MARKER_NS, 2, base))
        corner = self.machine.corner_xy if self.machine is not None else None
        if corner is not None:
            out.append(markers.sphere(MARKER_NS, 3, neato.ODOM_FRAME, corner, color='magenta'))
        else:
            out.append(markers.delete(MARKER_NS, 3, neato.ODOM_FRAME))
        state = self.machine.state if self.machine is not None else 'choosing a side'
        out.append(markers.text(MARKER_NS, 4, base, STATE_TEXT_XY,
                                '%s %s' % (self.side or '', state)))
        return out


    def _draw_contour(self):
        base, c = neato.BASE_FRAME, self.last_contour
        if c is None:
            out = [markers.delete(MARKER_NS, i, base) for i in (0, 1, 2)]
            label = 'nothing in range' if self.side else 'choosing a side'
        else:
            out = [markers.line_strip(MARKER_NS, 0, base, [(0.0, 0.0), c.foot_xy], color='cyan'),
                   markers.sphere(MARKER_NS, 1, base, c.foot_xy, color='yellow', diameter_m=0.1),
                   markers.sphere(MARKER_NS, 2, base, c.carrot_xy, color='orange',
                                  diameter_m=0.1)]
            label = '%.2f m' % c.distance_m
        out.append(markers.text(MARKER_NS, 4, base, STATE_TEXT_XY,
                                '%s %s' % (self.side or '', label)))
        return out


def main():
    run_node(WallFollow, 'wall_follow')
