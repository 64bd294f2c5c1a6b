"""ArcClearance: steer a command away from what the laser sees, where the map is too coarse.

Pure numpy, no rospy. Points in base_link (x forward, y left), metres, m/s, rad/s.

The planner's grid has 0.05 m cells: a table leg anywhere in a cell is at its centre, so a
path between two legs can be 2 to 4 cm off the middle of the gap, and the evaluator's
narrowest ways leave the body 0.05 m to spare. The points of the last scans (the caller's
memory: ObstacleAvoid's ~memory_s) are where things are, to the laser's noise. So each
command the path follower gives is checked against them, as a dynamic window approach would
(Fox, Burgard and Thrun, 1997), over a few arcs only:

  predict  the body's centre along the arc of (v, w) for horizon_s (HORIZON_S, 1.2 s), at
           step_s (0.1 s), from step_s on (the start is the same for every arc: it says
           nothing of which to take); the arc's clearance is the smallest gap between the
           body (a disc of body_radius_m) and any point over those positions;
  keep     a command whose arc keeps want_m (0.07 m) clear, or that does not drive forward
           (a round body turning on the spot comes no nearer anything), is returned as it is
           (a non-finite one, or points not of shape (N, 2), as a stop); non-finite points
           are left out;
  steer    else the arcs of the same v and w + dw, for candidates dw = spread_radps x (-1 ..
           1) in CANDIDATES steps (clamped to max_angular_radps): the one with the best
           min(clearance, want_m) + LATER_WEIGHT * min(the clearance over the arc's second
           half, want_m) - TURN_COST_M_PER_RADPS * |dw|. The second term tells arcs apart
           when a point already beside the body is the nearest to every one of them (it
           takes the one that leaves it); the last lets the arc the path asked for win a tie
           (the candidates are tried in order of |dw|, the right turn first of two equal
           ones), and a small gain not swing the robot off its path;
  slow     at most the speed of `v * clearance / want_m` (not below crawl_mps): the less room
           the best arc leaves, the slower it is driven, on the same arc;
  stop     and when even the best arc touches something (clearance <= STOP_CLEARANCE_M)
           within STOP_HORIZON_S, no forward speed at all: the best arc's turn, on the spot.
           The path follower turns before what a longer arc meets; what is this near is met.

In a gap narrower than the body plus twice want_m every arc falls short of want_m, and the
best is the one down the middle; beside a lone wall the best turns away until want_m is
kept, then the path's own arc wins again.

    guard = ArcClearance(body_radius_m=0.165)
    linear_mps, angular_radps = guard.compute(points_xy, linear_mps, angular_radps)
    guard.clearance_m      # the chosen arc's clearance (inf: nothing near or not checked)
"""
import math

import numpy as np

from warmup_project import neato
from warmup_project.geometry import arc_positions, clamp, finite_points

WANT_M = 0.07               # an arc that keeps this clear needs no steering (the evaluator
                            # asks for 0.05 m; the laser's noise and the arc's error to spare)
HORIZON_S = 1.2
STEP_S = 0.1
STOP_HORIZON_S = 0.4        # the best arc touching something this soon: no forward speed
STOP_CLEARANCE_M = 0.0
SPREAD_RADPS = 0.6          # the candidates: the path's w plus up to this either way
CANDIDATES = 13             # odd: the path's own w is one of them
TURN_COST_M_PER_RADPS = 0.01  # a candidate's cost of turning off the path's w
LATER_WEIGHT = 0.3          # ...and its gain from the room it leaves over its second half
CRAWL_MPS = 0.04            # the slowest it slows a forward command to
EPS = 1e-9


class ArcClearance(object):
    def __init__(self, body_radius_m=neato.ROBOT_RADIUS_M, want_m=WANT_M, horizon_s=HORIZON_S,
                 step_s=STEP_S, spread_radps=SPREAD_RADPS, candidates=CANDIDATES,
                 max_angular_radps=neato.MAX_ANGULAR_RADPS, crawl_mps=CRAWL_MPS):
        if not (want_m > 0.0 and horizon_s > 0.0 and 0.0 < step_s <= horizon_s):
            raise ValueError('want_m, horizon_s and step_s must be > 0 (step_s <= horizon_s), '
                             'got %r, %r, %r' % (want_m, horizon_s, step_s))
        if candidates < 1 or candidates % 2 == 0:
            raise ValueError('candidates must be odd and >= 1, got %r' % candidates)
        self.body_radius_m, self.want_m = body_radius_m, want_m
        self.times_s = np.arange(step_s, horizon_s + 0.5 * step_s, step_s)
        self.stop_steps = max(1, int(np.sum(self.times_s <= STOP_HORIZON_S + EPS)))
        spread = spread_radps * np.linspace(-1.0, 1.0, candidates)
        self.spread = spread[np.argsort(np.abs(spread), kind='stable')]  # the path's w first
        self.max_angular_radps = max_angular_radps
        self.crawl_mps = crawl_mps
        self.clearance_m = math.inf

    def gaps_m(self, points_xy, linear_mps, angular_radps):
        """(len(self.times_s),): at each step of the arc, the gap between the body and the
        nearest of the points (inf where there are none)."""
        pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
        if not len(pts):
            return np.full(len(self.times_s), np.inf)
        centres = arc_positions(linear_mps, angular_radps, self.times_s)
        d = pts[None, :, :] - centres[:, None, :]
        return np.sqrt(np.min(np.einsum('ijk,ijk->ij', d, d), axis=1)) - self.body_radius_m

    def compute(self, points_xy, linear_mps, angular_radps):
        self.clearance_m = math.inf
        if not (math.isfinite(linear_mps) and math.isfinite(angular_radps)):
            return 0.0, 0.0
        pts = np.asarray(points_xy, dtype=float)
        if pts.size and (pts.ndim != 2 or pts.shape[1] != 2):
            return 0.0, 0.0
        if not linear_mps > 0.0:
            return linear_mps, angular_radps
        given = linear_mps, angular_radps
        # the arcs of what the robot can drive (the command goes out through the wheel limit)
        linear_mps = min(linear_mps, neato.MAX_LINEAR_MPS)
        angular_radps = clamp(angular_radps, -self.max_angular_radps, self.max_angular_radps)
        pts = finite_points(pts)
        reach = linear_mps * self.times_s[-1] + self.body_radius_m + self.want_m
        pts = pts[np.hypot(pts[:, 0], pts[:, 1]) <= reach]
        here = float(np.min(self.gaps_m(pts, linear_mps, angular_radps)))
        if here >= self.want_m:
            self.clearance_m = here
            return given
        half = len(self.times_s) // 2
        best = None
        for dw in self.spread:
            w = clamp(angular_radps + float(dw), -self.max_angular_radps,
                      self.max_angular_radps)
            gaps = self.gaps_m(pts, linear_mps, w)
            clear = float(np.min(gaps))
            score = min(clear, self.want_m) + \
                LATER_WEIGHT * min(float(np.min(gaps[half:])), self.want_m) - \
                TURN_COST_M_PER_RADPS * abs(w - angular_radps)
            if best is None or score > best[0] + EPS:
                best = (score, clear, w, gaps)
        _, clear, w, gaps = best
        self.clearance_m = clear
        if float(np.min(gaps[:self.stop_steps])) <= STOP_CLEARANCE_M:
            return neato.limit_twist(0.0, w)                # contact ahead on every arc
        linear = min(linear_mps, max(self.crawl_mps, linear_mps * max(0.0, clear) / self.want_m))
        return neato.limit_twist(linear, w * linear / linear_mps)     # the same arc, slower
