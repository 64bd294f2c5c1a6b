"""The potential field of obstacle avoidance, and the two fixes it needs to reach a goal.

Everything here is in the robot's frame (base_link: x forward, y left, metres) and pure:
plain numpy arrays in, plain numbers out, no rospy.

The original's field (`PotentialField` with break_symmetry=False):
  attraction  the unit vector to the goal times attract_gain * tanh(distance / attract_scale_m):
              full strength far away, fading to zero at the goal;
  repulsion   over the obstacle points nearer than influence_m, the mean of
              (unit vector from the point to the robot) * (1/c - 1/c_max), where c is the point's
              clearance to the robot's body (distance minus the body radius, floored at
              min_clearance_m) and c_max the clearance at influence_m, so that a point's push falls
              off like 1/d and is zero at the edge of the influence radius; times repel_gain;
  total       their sum.

Improvement 1, the obstacle dead ahead (`break_symmetry=True`): with an obstacle straight
between the robot and the goal the repulsion points straight back at the attraction and the sum
has no sideways part, so the robot drives at the obstacle and stops (and between two obstacles
the sideways pushes cancel, so it squeezes into gaps narrower than it is). So the sum is steered
(`PotentialField.steer`): when the corridor along it (as wide as the robot plus
corridor_margin_m each side, ahead_m long) holds obstacle points, the sum is turned onto the free
corridor nearest in angle, searched outward in heading_step_rad steps. Where the forces cancel
the search starts from the goal's direction, and a tie between the two sides is broken
deterministically: the side the caller pinned (side_hint, so that the choice does not flip from
one noisy scan to the next), else the side with more free space (less obstacle "mass" within
lookahead), else left. Within ahead_m of the goal, with the corridor to it free, the force
points straight at the goal (there tanh leaves the attraction too weak to beat the repulsion of
a neighbouring obstacle). The controller feeds it a second of scans
(perception/scan_memory.py) so that the Neato's missing beams do not open false gaps.
`clearance_ahead` (the free length of the body's swept strip) is what
the speed law slows down for.

The navigator that uses the field over time, with its escape from local minima, is
control/field_navigator.py.
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import finite_points
from warmup_project.neato import ROBOT_RADIUS_M

LEFT, RIGHT = 1, -1          # sides, as the sign of y in base_link
Forces = namedtuple('Forces', 'attractive repulsive total')
Forces.__doc__ = """The field at the robot: three numpy (2,) vectors in base_link."""

# --- defaults (the controller exposes each as a ~param) -------------------------------------
ATTRACT_GAIN = 1.0             # attraction far from the goal (dimensionless force units)
ATTRACT_SCALE_M = 0.5          # tanh(distance / scale): attraction fades inside about this
REPEL_GAIN = 0.35              # repulsion per unit of 1/clearance (m)
INFLUENCE_M = 1.0              # obstacle points farther than this from base_link are ignored
MIN_CLEARANCE_M = 0.05         # floor of a point's clearance to the body (avoids 1/0)
CORRIDOR_MARGIN_M = 0.09       # the corridor to the goal is the body's width plus this each side
AHEAD_M = 1.0                  # how far along the way to the goal the corridor reaches
HEADING_STEP_RAD = math.radians(5.0)   # free headings are searched in steps of this
HYSTERESIS_RAD = math.radians(45.0)    # the other side must be this much nearer to switch
SHORT_LOOK = 0.5               # the second, shorter corridor, as a fraction of the first
CANCEL_RATIO = 0.2             # forces "cancel" when the sum is weaker than this * attraction
SIDE_LOOKAHEAD_M = 1.5         # free space is judged within this radius
TIE_EPS = 1e-9                 # obstacle masses closer than this are a tie (-> LEFT)
FOLLOW_M = 0.45                # boundary following keeps the nearest point this far from base_link
FOLLOW_GAIN = 3.0              # how hard boundary following corrects its distance (per m)
SIDE_SCORE_TIE = 0.2           # escape ways whose heading to the goal differ less are a tie
AHEAD_SIDE_MARGIN_M = 0.05     # clearance_ahead: the swept strip is the body plus this each side
AHEAD_REACH_M = 3.0            # clearance_ahead looks this far
EPS = 1e-9


def norm(v):
    return float(math.hypot(v[0], v[1]))


def _unit(v):
    n = norm(v)
    return np.zeros(2) if n < EPS else np.asarray(v, dtype=float) / n


def _perp_left(v):
    """v turned +90 degrees."""
    return np.array([-v[1], v[0]], dtype=float)


def corridor_points(points_xy, direction_xy, length_m, half_width_m):
    """The points inside the strip from the origin along direction, length_m long.

    Returns (points (K, 2), their distances along the direction (K,)).
    """
    pts = finite_points(points_xy)
    u = _unit(direction_xy)
    if not len(pts) or norm(u) < EPS:
        return pts[:0], np.zeros(0)
    along = pts @ u
    across = pts @ _perp_left(u)
    mask = (along > 0.0) & (along <= length_m) & (np.abs(across) <= half_width_m)
    return pts[mask], along[mask]


def free_side(points_xy, direction_xy, lookahead_m=SIDE_LOOKAHEAD_M):
    """LEFT or RIGHT of direction: the side with less obstacle mass within lookahead_m.

    A point at distance d weighs (lookahead - d), so near points count most; points behind the
    robot (relative to direction) count half. Ties go LEFT, so the choice is deterministic.
    """
    pts = finite_points(points_xy)
    u = _unit(direction_xy)
    if not len(pts) or norm(u) < EPS:
        return LEFT
    d = np.hypot(pts[:, 0], pts[:, 1])
    near = d < lookahead_m
    pts, d = pts[near], d[near]
    weight = (lookahead_m - d) * np.where(pts @ u >= 0.0, 1.0, 0.5)
    across = pts @ _perp_left(u)
    left_mass = float(weight[across > 0.0].sum())
    right_mass = float(weight[across < 0.0].sum())
    if right_mass + TIE_EPS < left_mass:
        return RIGHT
    return LEFT


def nearest_point(points_xy):
    """(point (2,), distance) of the point nearest base_link, or (None, inf)."""
    pts = finite_points(points_xy)
    if not len(pts):
        return None, math.inf
    d = np.hypot(pts[:, 0], pts[:, 1])
    i = int(np.argmin(d))
    return pts[i], float(d[i])


def clearance_ahead(points_xy, direction_xy, side_margin_m=AHEAD_SIDE_MARGIN_M,
                    body_radius_m=ROBOT_RADIUS_M, reach_m=AHEAD_REACH_M):
    """How far (m) the body can drive along direction before it touches a point; inf if free.

    Only the points in the body's swept strip (its radius plus side_margin_m each side) count,
    so obstacles beside a gap the robot is passing through do not slow it down (the
    repulsion keeps it off them).
    """
    _, along = corridor_points(points_xy, direction_xy, reach_m, body_radius_m + side_margin_m)
    if not len(along):
        return math.inf
    return max(float(along.min()) - body_radius_m, 0.0)


class PotentialField(object):
    """The field: compute(points_xy, goal_xy) -> Forces, pure (no state)."""

    def __init__(self, attract_gain=ATTRACT_GAIN, attract_scale_m=ATTRACT_SCALE_M,
                 repel_gain=REPEL_GAIN, influence_m=INFLUENCE_M, body_radius_m=ROBOT_RADIUS_M,
                 min_clearance_m=MIN_CLEARANCE_M, break_symmetry=True,
                 corridor_margin_m=CORRIDOR_MARGIN_M, ahead_m=AHEAD_M,
                 heading_step_rad=HEADING_STEP_RAD, hysteresis_rad=HYSTERESIS_RAD):
        if influence_m <= body_radius_m + min_clearance_m:
            raise ValueError('influence_m (%r) must exceed the body radius plus the minimum '
                             'clearance (%r)' % (influence_m, body_radius_m + min_clearance_m))
        self.attract_gain = attract_gain
        self.attract_scale_m = attract_scale_m
        self.repel_gain = repel_gain
        self.influence_m = influence_m
        self.body_radius_m = body_radius_m
        self.min_clearance_m = min_clearance_m
        self.break_symmetry = break_symmetry
        self.corridor_margin_m = corridor_margin_m
        self.ahead_m = ahead_m
        self.heading_step_rad = heading_step_rad
        self.hysteresis_rad = hysteresis_rad

    def attractive(self, goal_xy):
        """attract_gain * tanh(|goal| / scale) along the goal's direction."""
        g = np.asarray(goal_xy, dtype=float).reshape(2)
        dist = norm(g)
        if dist < EPS:
            return np.zeros(2)
        return g / dist * self.attract_gain * math.tanh(dist / self.attract_scale_m)

    def repulsive(self, points_xy):
        """The mean 1/clearance push of the points within influence_m, away from them."""
        pts = finite_points(points_xy)
        if not len(pts):
            return np.zeros(2)
        d = np.hypot(pts[:, 0], pts[:, 1])
        near = (d < self.influence_m) & (d > EPS)
        if not near.any():
            return np.zeros(2)
        pts, d = pts[near], d[near]
        clearance = np.maximum(d - self.body_radius_m, self.min_clearance_m)
        edge = self.influence_m - self.body_radius_m
        magnitude = 1.0 / clearance - 1.0 / edge
        away = -pts / d[:, None]
        return self.repel_gain * (away * magnitude[:, None]).mean(axis=0)

    def corridor_half_width_m(self):
        return self.body_radius_m + self.corridor_margin_m

    def blocked(self, points_xy, direction_xy, length_m=None):
        """Distance along direction to the nearest point in the corridor that way, or None if clear.

        The corridor is the body's width plus corridor_margin_m each side, length_m (default
        ahead_m) long.
        """
        length = self.ahead_m if length_m is None else length_m
        _, along = corridor_points(points_xy, direction_xy, length, self.corridor_half_width_m())
        return float(along.min()) if len(along) else None

    def free_heading(self, points_xy, reference_xy, length_m, prefer_side=0):
        """(unit vector, side) of the free corridor nearest in angle to reference, or (None, 0).

        Headings are tried in heading_step_rad steps on both sides of reference. side is the
        side turned to (0 when reference itself is free). With prefer_side (LEFT/RIGHT) that
        side wins unless the other side's free heading is nearer by more than hysteresis_rad,
        so a choice once made does not flip on one noisy scan; with no preference the nearer
        side wins, and a tie (an obstacle dead ahead) goes to free_side(). Deterministic.
        """
        pts = finite_points(points_xy)
        ref = math.atan2(reference_xy[1], reference_xy[0])
        steps = int(round(math.pi / self.heading_step_rad))
        offsets = np.arange(-steps, steps + 1) * self.heading_step_rad
        angles = ref + offsets
        dirs = np.column_stack((np.cos(angles), np.sin(angles)))          # (K, 2)
        if len(pts):
            along = pts @ dirs.T                                           # (N, K)
            across = pts @ np.column_stack((-dirs[:, 1], dirs[:, 0])).T
            hit = (along > 0.0) & (along <= length_m) & \
                (np.abs(across) <= self.corridor_half_width_m())
            free = ~hit.any(axis=0)
        else:
            free = np.ones(len(offsets), dtype=bool)
        if free[steps]:
            return dirs[steps], 0
        left = [k for k in range(steps + 1, len(offsets)) if free[k]]
        right = [k for k in range(steps - 1, -1, -1) if free[k]]
        best = {LEFT: left[0] if left else None, RIGHT: right[0] if right else None}
        if best[LEFT] is None and best[RIGHT] is None:
            return None, 0
        turn = {s: (abs(offsets[k]) if k is not None else math.inf) for s, k in best.items()}
        if prefer_side in (LEFT, RIGHT):
            side = prefer_side
            if turn[-side] + self.hysteresis_rad < turn[side]:
                side = -side
        elif abs(turn[LEFT] - turn[RIGHT]) < 0.5 * self.heading_step_rad:
            side = free_side(pts, reference_xy)      # symmetric: the side with more room
        else:
            side = LEFT if turn[LEFT] < turn[RIGHT] else RIGHT
        return dirs[best[side]], side

    def steer(self, points_xy, goal_xy, total, side_hint=0):
        """(total, side): the summed force turned onto the nearest free corridor when it is blocked.

        Within ahead_m of the goal, with the corridor to the goal free: straight to the goal.
        The reference direction is the summed force, or the goal's when the forces nearly
        cancel (an obstacle dead ahead). The side: side_hint if given (see free_heading), else
        the nearer free heading, a tie going to free_side(). With no free corridor within 90
        degrees a corridor SHORT_LOOK as long is tried; with none at all the force is left as
        it is (the local-minimum escape deals with that).
        """
        g = np.asarray(goal_xy, dtype=float).reshape(2)
        att = self.attractive(g)
        if norm(g) <= self.ahead_m and self.blocked(points_xy, g, norm(g)) is None:
            # the final approach: the whole way to the goal is free, so go straight there (near
            # the goal tanh leaves the attraction too weak to beat a neighbour's repulsion)
            return _unit(g) * max(norm(total), norm(att)), 0
        reference = total if norm(total) > CANCEL_RATIO * norm(att) else g
        if norm(reference) < EPS:
            return total, 0
        length = min(self.ahead_m, norm(g))
        if self.blocked(points_xy, reference, length) is None:
            return total, 0
        heading, side = self.free_heading(points_xy, reference, length, side_hint)
        if heading is None or float(np.dot(heading, _unit(reference))) < 0.0:
            # nothing free within 90 degrees that far: a shorter look finds the gaps in clutter
            near, near_side = self.free_heading(points_xy, reference, SHORT_LOOK * length,
                                                side_hint)
            if near is not None and float(np.dot(near, _unit(reference))) >= 0.0:
                heading, side = near, near_side
        if heading is None:
            return total, 0
        return heading * max(norm(total), norm(att)), side

    def compute(self, points_xy, goal_xy, side_hint=0):
        """Forces(attractive, repulsive, total) at the robot for obstacle points and a goal."""
        att = self.attractive(goal_xy)
        rep = self.repulsive(points_xy)
        total = att + rep
        if self.break_symmetry:
            total, _ = self.steer(points_xy, goal_xy, total, side_hint)
        return Forces(att, rep, total)


def boundary_force(points_xy, side, follow_m=FOLLOW_M, gain=FOLLOW_GAIN):
    """A unit vector that follows the nearest obstacle's boundary, or None with nothing near.

    side LEFT: go round the obstacle leftwards (it stays on the robot's right); RIGHT: the
    mirror. The vector is the boundary's tangent plus a correction that holds the nearest point
    follow_m from base_link.
    """
    p, d = nearest_point(points_xy)
    if p is None or d < EPS:
        return None
    away = -p / d
    tangent = -_perp_left(away) if side == LEFT else _perp_left(away)
    # too near: lean out; too far: lean in (bounded so the tangent always dominates)
    correction = max(-1.0, min(1.0, gain * (follow_m - d)))
    return _unit(tangent + correction * away)


def escape_side(points_xy, goal_xy, side_hint=0):
    """The way round the nearest obstacle whose first step points more toward the goal.

    When both ways are about as good (a trap straight across the way), side_hint if given,
    else free_side().
    """
    g = _unit(np.asarray(goal_xy, dtype=float).reshape(2))
    scores = {}
    for side in (LEFT, RIGHT):
        f = boundary_force(points_xy, side)
        scores[side] = -math.inf if f is None else float(np.dot(f, g))
    if abs(scores[LEFT] - scores[RIGHT]) > SIDE_SCORE_TIE:
        return LEFT if scores[LEFT] > scores[RIGHT] else RIGHT
    if side_hint in (LEFT, RIGHT):
        return side_hint
    return free_side(points_xy, g)
