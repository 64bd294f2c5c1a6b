"""Person-sized things in one Neato scan: clusters, legs, leg pairs. Pure: numpy in, tuples out.

detect(scan_xy) takes the walls out (perception.wall_runs.find_walls), splits the rest into
clusters in the laser's bearing order (where two consecutive points are more than
cluster_gap_m apart or a wall point lies between), and returns the person-sized candidates:
a pair of leg-sized clusters (each at most LEG_MAX_WIDTH_M across, centres PAIR_MIN_M..
PAIR_MAX_M apart) -> PAIR; a single cluster WIDE_MIN_M..WIDE_MAX_M across -> WIDE; a lone
leg -> LEG. Refused: anything wider; as a wide cluster, one that is flat (its points on a
line within STRAIGHT_RMS_M) or one arc of a big circle (a drum: radius over
MAX_ROUND_RADIUS_M); as a leg, a flat piece wider than LEG_FLAT_MAX_M. A leg may be a single
point: a person 0.3 to 0.6 m away shows 1 to 4 points a leg, the Neato missing most beams.
'Strong' candidates are the well-seen ones, by shape alone: a pair with STRONG_LEG_POINTS
points on each leg, a wide cluster of STRONG_WIDE_POINTS points or more, a lone leg of
STRONG_LEG_ALONE_POINTS points, or half the beams a leg subtends where it is if fewer
(strong_leg_alone_points), that are not on a line. Whether a candidate moves is not
judged here (perception.background does that, against the scans before).

PersonEstimate is what every person estimator hands out (perception.person_tracker,
perception.centroid_baseline).
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import finite_points, fit_line
from warmup_project.neato import MIN_VISIBLE_RANGE_M, SCAN_INCREMENT_RAD
from warmup_project.perception.wall_runs import SENSOR_XY, find_walls

# --- the person, as the recordings and the simulator show one ----------------------------
LEG_RADIUS_M = 0.06                 # a leg, seen by the laser at shin height
LEG_SEPARATION_M = 0.25             # centre to centre, standing
# The centroid of the visible half of a round leg lies this far in front of its centre.
LEG_CENTRE_OFFSET_M = LEG_RADIUS_M * math.pi / 4.0
MAX_PERSON_SPEED_MPS = 1.0          # a walking person; faster is a jump, not a walk

# --- clustering and candidates --------------------------------------------------------------
CLUSTER_GAP_M = 0.10                # consecutive points further apart start a new cluster
LEG_MAX_WIDTH_M = 0.20              # one leg, with noise and an oblique view
LEG_FLAT_MAX_M = 0.13               # a leg is round: a flat piece wider than this is no leg
PAIR_MIN_M = 0.10                   # two leg clusters whose centres are this far apart...
PAIR_MAX_M = 0.50                   # ...up to this, are one person's legs
WIDE_MIN_M = 0.10                   # one cluster this wide may be both legs together
WIDE_MAX_M = 0.55                   # anything wider is a piece of furniture or a wall
STRAIGHT_RMS_M = 0.006              # points this close to a line are a flat surface, not legs
STRAIGHT_MIN_POINTS = 3             # ...judged only with at least this many points
MAX_ROUND_RADIUS_M = 0.2            # one arc rounder than this is no leg, skirt or person
ROUND_RMS_M = 0.01                  # ...when its points fit one circle this well
ROUND_MIN_POINTS = 5                # ...judged only with at least this many points
STRONG_LEG_POINTS = 2               # a track starts on a pair only if each leg has this many
STRONG_WIDE_POINTS = 3              # ...or on a wide cluster with this many points...
STRONG_LEG_ALONE_POINTS = 5         # ...or on a round lone leg seen with this many, or
STRONG_LEG_ALONE_SHARE = 0.5        # ...with this share of the beams a leg subtends where it
STRONG_LEG_ALONE_MIN_POINTS = 4     # is (fewer further off), but never fewer than this (3 points
                                    # are any corner, and say little of a curve): a
                                    # person standing side on shows one leg, the other behind
                                    # it, and at 1 m a leg subtends 7 beams (4 returns)
MIN_RANGE_M = MIN_VISIBLE_RANGE_M   # the laser sees nothing nearer

PAIR, WIDE, LEG, COAST, CENTROID = 'pair', 'wide', 'leg', 'coast', 'centroid'


class PersonEstimate(namedtuple('PersonEstimate', 'x_m y_m vx_mps vy_mps seen unseen_s kind')):
    """The person in base_link: position (m), velocity over the ground in base_link's axes
    (m/s; 0 for the baseline), seen (a match in this scan), unseen_s (time since the last
    match), kind (PAIR, WIDE, LEG, COAST or CENTROID)."""
    __slots__ = ()

    @property
    def range_m(self):
        return math.hypot(self.x_m, self.y_m)

    @property
    def bearing_rad(self):
        return math.atan2(self.y_m, self.x_m)

    @property
    def xy(self):
        return (self.x_m, self.y_m)


Candidate = namedtuple('Candidate', 'x_m y_m kind width_m points strong xy legs_xy',
                       defaults=((),))
Candidate.__doc__ = """A person-sized thing in base_link: centre, kind (PAIR, WIDE, LEG),
width across (m), number of scan points, strong (enough points to start a track on by shape
alone), xy (its (K, 2) points), legs_xy (a pair's two leg centres; () for the others)."""


# --- pure steps -------------------------------------------------------------------------


def sort_by_bearing(xy, origin=SENSOR_XY):
    """The points ordered counter-clockwise by their bearing from origin (the laser)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return xy[np.argsort(np.arctan2(xy[:, 1] - origin[1], xy[:, 0] - origin[0]), kind='stable')]


def clusters(xy, gap_m=CLUSTER_GAP_M, split=None, wrap=True):
    """Split points (sorted by bearing) where consecutive points are over gap_m apart, and
    where split (a mask, e.g. of removed wall points between them) is true; the masked
    points themselves are left out. Returns a list of (K, 2) arrays; with wrap (a whole
    scan), the first and the last join when they meet across the back.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    split = np.zeros(len(xy), dtype=bool) if split is None else np.asarray(split, dtype=bool)
    groups, current, prev = [], [], None
    points, masked = xy.tolist(), split.tolist()     # plain floats: a loop over numpy
    for i, (x, y) in enumerate(points):               # scalars costs more than the work
        if masked[i]:
            prev = None
            if current:
                groups.append(current)
            current = []
            continue
        if prev is not None and math.hypot(x - prev[0], y - prev[1]) > gap_m:
            groups.append(current)
            current = []
        current.append(i)
        prev = (x, y)
    if current:
        groups.append(current)
    if wrap and len(groups) > 1 and groups[0][0] == 0 and groups[-1][-1] == len(xy) - 1 and \
            math.hypot(*(xy[0] - xy[-1])) <= gap_m:
        groups[0] = groups.pop() + groups[0]
    return [xy[g] for g in groups]


def _width(pts):
    """How wide a cluster is: the largest distance of its points from their first one, or
    the extent of the end points, whichever is larger."""
    if len(pts) < 2:
        return 0.0
    return float(max(np.max(np.hypot(*(pts - pts[0]).T)), np.max(np.hypot(*(pts - pts[-1]).T))))


def _centre_behind_surface(c, offset_m=LEG_CENTRE_OFFSET_M, origin=SENSOR_XY):
    """A round thing's centre, from the centroid of the surface the laser (at origin) sees."""
    dx, dy = c[0] - origin[0], c[1] - origin[1]
    r = math.hypot(dx, dy)
    if r < 1e-9:
        return float(c[0]), float(c[1])
    return float(c[0] + dx * offset_m / r), float(c[1] + dy * offset_m / r)


def fit_circle(pts):
    """(centre x, centre y, radius, rms distance to the circle) by the algebraic (Kasa) fit,
    or None for fewer than 3 points or points on a line."""
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    if len(pts) < 3:
        return None
    m = pts.mean(axis=0)
    q = pts - m                                 # centred for conditioning
    a = np.column_stack((q, np.ones(len(q))))
    b = -(q[:, 0] ** 2 + q[:, 1] ** 2)
    sol, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
    if rank < 3:
        return None
    cx, cy = -sol[0] / 2.0, -sol[1] / 2.0
    r2 = cx * cx + cy * cy - sol[2]
    if not np.isfinite(r2) or r2 <= 0.0:
        return None
    r = math.sqrt(r2)
    rms = float(np.sqrt(np.mean((np.hypot(q[:, 0] - cx, q[:, 1] - cy) - r) ** 2)))
    return float(cx + m[0]), float(cy + m[1]), r, rms


def is_big_round(pts, max_radius_m=MAX_ROUND_RADIUS_M, rms_m=ROUND_RMS_M,
                 min_points=ROUND_MIN_POINTS):
    """True for points on one arc of a circle bigger than a leg or a person (a bin, a drum,
    a pillar); two legs side by side are two small arcs and fit no one circle."""
    if len(pts) < min_points:
        return False
    fit = fit_circle(pts)
    return fit is not None and fit[3] < rms_m and fit[2] > max_radius_m


def strong_leg_alone_points(range_m):
    """How many points make a lone leg at range_m (from the laser) strong: STRONG_LEG_ALONE_POINTS,
    or STRONG_LEG_ALONE_SHARE of the beams a leg subtends there if fewer, but at least
    STRONG_LEG_ALONE_MIN_POINTS."""
    beams = 2.0 * LEG_RADIUS_M / (max(range_m, MIN_RANGE_M) * SCAN_INCREMENT_RAD)
    return max(STRONG_LEG_ALONE_MIN_POINTS,
               min(STRONG_LEG_ALONE_POINTS, int(math.ceil(STRONG_LEG_ALONE_SHARE * beams))))


def is_straight(pts, rms_m=STRAIGHT_RMS_M, min_points=STRAIGHT_MIN_POINTS):
    """True for points lying on a line (a piece of a flat surface); legs are round."""
    return len(pts) >= min_points and fit_line(pts)[2] < rms_m


def person_candidates(groups, leg_max_width_m=LEG_MAX_WIDTH_M, pair_min_m=PAIR_MIN_M,
                      pair_max_m=PAIR_MAX_M, wide_min_m=WIDE_MIN_M, wide_max_m=WIDE_MAX_M):
    """Person-sized candidates from clusters: leg pairs, wide clusters, lone legs.

    A cluster at least wide_min_m across whose points lie on a line (is_straight) is a piece
    of a flat surface, not a person (a leg's arc is 2-3 cm deep over its 12 cm).
    """
    legs, out = [], []
    for g in groups:
        w = _width(g)
        if w > wide_max_m:
            continue                                   # too big for a person
        straight = is_straight(g)
        flat = w >= wide_min_m and straight
        centre = _centre_behind_surface(g.mean(axis=0))
        if w <= leg_max_width_m and not (flat and w > LEG_FLAT_MAX_M):
            legs.append((centre, w, g, straight))
        if wide_min_m <= w and not flat and not is_big_round(g):
            out.append(Candidate(centre[0], centre[1], WIDE, w, len(g),
                                 len(g) >= STRONG_WIDE_POINTS, g))
    for i in range(len(legs)):
        for j in range(i + 1, len(legs)):
            (a, wa, ga, _), (b, wb, gb, _) = legs[i], legs[j]
            sep = math.hypot(a[0] - b[0], a[1] - b[1])
            if not pair_min_m <= sep <= pair_max_m:
                continue
            out.append(Candidate(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), PAIR,
                                 sep + wa / 2.0 + wb / 2.0, len(ga) + len(gb),
                                 min(len(ga), len(gb)) >= STRONG_LEG_POINTS,
                                 np.vstack((ga, gb)), (tuple(a), tuple(b))))
    for c, w, g, straight in legs:
        # a lone leg well seen and round (its other leg lost in missing beams, or behind it)
        # may start a track too: its arc is no straight line
        seen_from = math.hypot(c[0] - SENSOR_XY[0], c[1] - SENSOR_XY[1])
        out.append(Candidate(c[0], c[1], LEG, w, len(g),
                             len(g) >= strong_leg_alone_points(seen_from) and not straight, g))
    return out


def detect(scan_xy, cluster_gap_m=CLUSTER_GAP_M, remove_walls=True):
    """One scan's person candidates and walls: (candidates, walls, wall mask over the sorted
    points, the sorted points)."""
    xy = sort_by_bearing(finite_points(scan_xy))
    xy = xy[np.hypot(xy[:, 0], xy[:, 1]) >= MIN_RANGE_M] if len(xy) else xy
    if remove_walls:
        mask, walls = find_walls(xy)
    else:
        mask, walls = np.zeros(len(xy), dtype=bool), []
    # a removed wall point between two others separates them
    groups = clusters(xy, cluster_gap_m, split=mask)
    return person_candidates(groups), walls, mask, xy
