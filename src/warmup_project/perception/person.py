"""Where the person is, one Neato scan at a time. Pure: numpy in, plain numbers out, no rospy.

Two estimators with the same face, so a controller or the bag report can use either:

    est = PersonTracker()                     # or CentroidBaseline()
    person = est.update(scan_xy, time_s, odom_pose)   # -> PersonEstimate or None

scan_xy is an (N, 2) array of points in base_link (neato.Scan.xy), time_s the scan's time,
odom_pose the robot's Pose2D in odom at that time (optional: without it the robot is taken
to stand still, and the tracker's velocity absorbs the robot's own motion). The estimate is
in base_link: x_m, y_m, with range_m and bearing_rad.

CentroidBaseline is the original project's method: the centre of mass of every point in a
front window of bearing and range. Anything in the window (a wall, a chair) pulls it.

PersonTracker is the improvement its authors named:
  1. walls out: straight runs of points (a line through them within WALL_TOL_M, at least
     WALL_MIN_POINTS points spanning WALL_MIN_LENGTH_M, no gap over WALL_MAX_GAP_M unless it
     spans at most WALL_MAX_GAP_RAD seen from the laser) are found by a deterministic
     RANSAC over pairs of scan points and removed, together with the points on their
     extension up to WALL_EXTEND_M beyond the run's ends (a wall seen through missing beams);
  2. clusters: the remaining points in the laser's bearing order, split where two
     consecutive points are more than cluster_gap_m apart or a wall point lies between;
  3. person-sized candidates: a pair of leg-sized clusters (each at most LEG_MAX_WIDTH_M
     across, centres PAIR_MIN_M..PAIR_MAX_M apart) -> 'pair'; a single cluster
     WIDE_MIN_M..WIDE_MAX_M across -> 'wide'; a lone leg -> 'leg' (it may keep a track;
     only a well-seen one may start one). Refused: anything wider; as a wide cluster, one that is flat (its
     points on a line within STRAIGHT_RMS_M) or one arc of a big circle (a drum: radius
     over MAX_ROUND_RADIUS_M); as a leg, a flat piece wider than LEG_FLAT_MAX_M. 'Strong'
     candidates, the only ones a track may start on: a pair with STRONG_LEG_POINTS points
     on each leg, a wide cluster of STRONG_WIDE_POINTS points or more, a lone leg of
     STRONG_LEG_ALONE_POINTS points that are not on a line;
  4. the track: an alpha-beta filter in odom (so that the robot's own motion does not move
     the person), continued by the candidate nearest its prediction within gate_m (the
     gate grows with the time unseen; a lone leg counts as a little further). Unmatched, it
     coasts on its prediction for coast_s, keeping its velocity COAST_HOLD_S, then fading it;
     then it is lost (None). Time with no scan at all (a blind, frozen or refused laser: the
     scans come more than OUTAGE_GAP_S apart) is not counted in coast_s, up to OUTAGE_MAX_S
     of it: the person was not looked for then, so the track comes back from an outage still
     coasting, its gate grown with the whole time unseen. A new track: every strong
     candidate in the acquisition window
     starts a tentative track (up to MAX_TENTATIVE); the first seen in confirm_scans
     scans, CONFIRM_STRONG of them strong (its start included), becomes the track. For
     REACQUIRE_S after a loss, candidates within REACQUIRE_M of where the person was last seen,
     plus the REACQUIRE_WALK_MPS walk since then (at most REACQUIRE_MAX_M), may start one
     outside the window too. An odometry jump or time going backwards drops
     the track.

Known limit: a round obstacle (a drum, a bin) as near as the person when a track starts can
be taken for a pair of legs when missing beams break its arc into two leg-sized pieces; once
the person is tracked, the gate keeps the track off it.
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import to_local, to_parent, wrap_angle
from warmup_project.neato import LASER_X_M, LASER_Y_M, MIN_VISIBLE_RANGE_M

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
STRONG_LEG_ALONE_POINTS = 5         # ...or on a round lone leg seen with this many

# --- walls --------------------------------------------------------------------------------
WALL_TOL_M = 0.03                   # a point this close to a line lies on it
WALL_MIN_LENGTH_M = 0.50            # a straight run at least this long is a wall (two legs
                                    # side by side span 0.37 m)
WALL_MIN_POINTS = 5                 # with at least this many points
WALL_MAX_GAP_M = 0.60               # a run of a wall may miss this much (missing beams)...
WALL_MAX_GAP_RAD = math.radians(20.0)  # ...or this much seen from the laser (far or grazing
                                    # walls: the recordings miss runs of 8 to 52 beams)
WALL_EXTEND_M = 2.0                 # points on the line this far beyond a run's ends: wall too
WALL_MAX_LINES = 8                  # at most this many walls per scan
WALL_HYPOTHESIS_OFFSETS = (3, 6, 12)  # a line is tried through points i and i+k (bearing order)
WALL_MIN_HYPOTHESIS_M = 0.10        # two points closer than this give no usable direction
WALL_TRIES = 60                     # best-supported hypotheses checked per wall

# --- the track ----------------------------------------------------------------------------
GATE_M = 0.35                       # a candidate this close to the prediction continues the track
GATE_GROWTH_MPS = 0.3               # the gate grows by this per second unseen
COAST_S = 1.0                       # keep the track this long with no match, then lose it
ODOM_JUMP_M = 0.5                   # the odometry moved this far between two scans: it was
ODOM_JUMP_RAD = 1.0                 # reset (or it jumped), and the track cannot be trusted
COAST_HOLD_S = 0.6                  # a track unseen this long keeps its velocity (missing beams
                                    # hide a walking person for a scan or two: fading at once
                                    # made the follower trail a walker by 6 cm)...
COAST_VELOCITY_TAU_S = 0.5          # ...then the velocity fades with this time constant
OUTAGE_GAP_S = 0.5                  # scans further apart than this: the laser was out (blind,
                                    # frozen, refused) for the rest of the gap, and time with no
                                    # scan at all does not count against a track: it coasts on...
OUTAGE_MAX_S = 4.0                  # ...but for this much outage at most: after a longer one
                                    # the person may be anywhere, and a new track must be
                                    # confirmed (near where they were last seen, or in front)
MAX_TENTATIVE = 5                   # tentative tracks kept while looking for a person
CONFIRM_SCANS = 3                   # scans a tentative track is seen in (each within coast_s
                                    # of the last) before it is reported...
CONFIRM_STRONG = 2                  # ...of which this many with a person-like (strong) match
ALPHA = 0.6                         # position gain of the alpha-beta filter
BETA = 0.15                         # velocity gain
LEG_ONLY_PENALTY_M = 0.10           # a lone leg counts as this much further than a person
REACQUIRE_M = 1.0                   # a lost person is looked for this near where last seen,
REACQUIRE_WALK_MPS = 0.3            # ...plus as far as they can have walked since (a walk),
REACQUIRE_MAX_M = 2.5               # ...at most this far...
REACQUIRE_S = 5.0                   # ...for this long after the loss, also outside the
                                    # acquisition window
ACQUIRE_BEARING_RAD = math.radians(60.0)   # a new track starts within this of the front...
ACQUIRE_RANGE_M = 2.5               # ...and this near
MIN_RANGE_M = MIN_VISIBLE_RANGE_M   # the laser sees nothing nearer
# Where the beams start, in base_link: points are ordered by their bearing from here, so that
# a near thing and the wall behind it do not interleave (their bearings from base_link's
# origin differ, the laser's own do not).
SENSOR_XY = (LASER_X_M, LASER_Y_M)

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


Candidate = namedtuple('Candidate', 'x_m y_m kind width_m points strong')
Candidate.__doc__ = """A person-sized thing in base_link: centre, kind (PAIR, WIDE, LEG),
width across (m), number of scan points, strong (enough points to start a track on)."""

Wall = namedtuple('Wall', 'start end points')
Wall.__doc__ = """A straight run of points: its end points (x, y) in base_link, point count."""


# --- pure steps -------------------------------------------------------------------------

def as_points(scan_xy):
    """An (N, 2) float array of the finite points of scan_xy."""
    xy = np.asarray(scan_xy, dtype=float).reshape(-1, 2)
    return xy[np.all(np.isfinite(xy), axis=1)]


def in_window(xy, half_width_rad, max_range_m, min_range_m=MIN_RANGE_M, centre_rad=0.0):
    """A mask of the points within +-half_width of centre_rad and within [min, max] range."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    r = np.hypot(xy[:, 0], xy[:, 1])
    b = np.arctan2(xy[:, 1], xy[:, 0]) - centre_rad
    b = (b + math.pi) % (2.0 * math.pi) - math.pi
    return (np.abs(b) <= half_width_rad) & (r <= max_range_m) & (r >= min_range_m)


def window_centroid(xy, half_width_rad, max_range_m, min_range_m=MIN_RANGE_M):
    """The original's person: the centre of mass (x, y) of the points in the front window,
    or None when the window is empty."""
    xy = as_points(xy)
    sel = xy[in_window(xy, half_width_rad, max_range_m, min_range_m)]
    if len(sel) == 0:
        return None
    c = sel.mean(axis=0)
    return float(c[0]), float(c[1])


def sort_by_bearing(xy, origin=SENSOR_XY):
    """The points ordered counter-clockwise by their bearing from origin (the laser)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return xy[np.argsort(np.arctan2(xy[:, 1] - origin[1], xy[:, 0] - origin[0]), kind='stable')]


def _fit_line(pts):
    """(centre, unit direction, rms distance to the line) by total least squares."""
    c = pts.mean(axis=0)
    if len(pts) < 2:
        return c, np.array([1.0, 0.0]), 0.0
    d = pts - c
    _, s, vt = np.linalg.svd(d, full_matrices=False)
    rms = s[-1] / math.sqrt(len(pts)) if len(s) > 1 else 0.0
    return c, vt[0], float(rms)


def _runs(t, max_gap):
    """Index runs of sorted 1-D positions t with no step over max_gap: list of (i0, i1)."""
    if len(t) == 0:
        return []
    breaks = np.nonzero(np.diff(t) > max_gap)[0]
    starts = np.concatenate(([0], breaks + 1))
    ends = np.concatenate((breaks + 1, [len(t)]))
    return list(zip(starts, ends))


def find_walls(xy, tol_m=WALL_TOL_M, min_length_m=WALL_MIN_LENGTH_M,
               min_points=WALL_MIN_POINTS, max_gap_m=WALL_MAX_GAP_M, extend_m=WALL_EXTEND_M,
               max_lines=WALL_MAX_LINES):
    """Straight runs in the points (sorted by bearing). Returns (mask of wall points, [Wall]).

    Deterministic: lines are tried through pairs of points (i, i+k) in bearing order; the
    best-supported one whose inliers form a run long enough is taken, refitted, its points
    (and those on its extension within extend_m beyond its ends) removed, and so on.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = len(xy)
    wall = np.zeros(n, dtype=bool)
    walls = []
    for _ in range(max_lines):
        idx = np.nonzero(~wall)[0]
        if len(idx) < min_points:
            break
        pts = xy[idx]
        m = len(pts)
        ia, ib = [], []
        for k in WALL_HYPOTHESIS_OFFSETS:
            if k < m:
                ia.append(np.arange(m - k))
                ib.append(np.arange(k, m))
        if not ia:
            break
        ia, ib = np.concatenate(ia), np.concatenate(ib)
        d = pts[ib] - pts[ia]
        length = np.hypot(d[:, 0], d[:, 1])
        ok = length >= WALL_MIN_HYPOTHESIS_M
        if not np.any(ok):
            break
        ia, d, length = ia[ok], d[ok], length[ok]
        normal = np.column_stack((-d[:, 1], d[:, 0])) / length[:, None]
        offset = np.sum(normal * pts[ia], axis=1)
        dist = np.abs(pts @ normal.T - offset[None, :])          # (m, H)
        support = np.sum(dist <= tol_m, axis=0)
        found = None
        for h in np.argsort(-support, kind='stable')[:WALL_TRIES]:
            if support[h] < min_points:
                break
            found = _wall_run(pts, dist[:, h] <= tol_m, tol_m, min_length_m, min_points,
                              max_gap_m)
            if found is not None:
                break
        if found is None:
            break
        members, centre, direction, t_lo, t_hi = found
        # the wall's extension: points on the line a little beyond the run's ends
        rel = xy - centre
        t_all = rel @ direction
        off_all = np.abs(rel @ np.array([-direction[1], direction[0]]))
        on_line = (off_all <= tol_m) & (t_all >= t_lo - extend_m) & (t_all <= t_hi + extend_m)
        wall[idx[members]] = True
        wall |= on_line
        walls.append(Wall(tuple(centre + t_lo * direction), tuple(centre + t_hi * direction),
                          int(np.count_nonzero(members))))
    return wall, walls


def _wall_runs(pts, t, max_gap_m, max_gap_rad=WALL_MAX_GAP_RAD, origin=SENSOR_XY):
    """Index runs of points sorted along a line (positions t): a step joins a run when it is
    at most max_gap_m long, or spans at most max_gap_rad seen from the laser."""
    if len(t) == 0:
        return []
    b = np.arctan2(pts[:, 1] - origin[1], pts[:, 0] - origin[0])
    step_rad = np.abs((np.diff(b) + math.pi) % (2.0 * math.pi) - math.pi)
    joined = (np.diff(t) <= max_gap_m) | (step_rad <= max_gap_rad)
    breaks = np.nonzero(~joined)[0]
    starts = np.concatenate(([0], breaks + 1))
    ends = np.concatenate((breaks + 1, [len(t)]))
    return list(zip(starts, ends))


def _wall_run(pts, inlier, tol_m, min_length_m, min_points, max_gap_m):
    """The longest gap-limited run of a line's inliers, refitted; None if it is no wall."""
    sel = np.nonzero(inlier)[0]
    centre, direction, _ = _fit_line(pts[sel])
    t = (pts[sel] - centre) @ direction
    order = np.argsort(t)
    best = None
    for i0, i1 in _wall_runs(pts[sel[order]], t[order], max_gap_m):
        run = sel[order[i0:i1]]
        span = t[order[i1 - 1]] - t[order[i0]]
        if len(run) >= min_points and span >= min_length_m:
            if best is None or len(run) > len(best):
                best = run
    if best is None:
        return None
    centre, direction, _ = _fit_line(pts[best])
    rel = pts - centre
    t = rel @ direction
    off = np.abs(rel @ np.array([-direction[1], direction[0]]))
    t_best = t[best]
    lo, hi = t_best.min(), t_best.max()
    members = (off <= tol_m) & (t >= lo - max_gap_m) & (t <= hi + max_gap_m)
    members[best] = True
    return members, centre, direction, float(t[members].min()), float(t[members].max())


def clusters(xy, gap_m=CLUSTER_GAP_M, split=None, wrap=True):
    """Split points (sorted by bearing) where consecutive points are over gap_m apart, and
    where split (a mask, e.g. of removed wall points between them) is true; the masked
    points themselves are left out. Returns a list of (K, 2) arrays; with wrap (a whole
    scan), the first and the last join when they meet across the back.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    split = np.zeros(len(xy), dtype=bool) if split is None else np.asarray(split, dtype=bool)
    groups, current, prev = [], [], None
    for i in range(len(xy)):
        if split[i]:
            prev = None
            if current:
                groups.append(current)
            current = []
            continue
        if prev is not None and math.hypot(*(xy[i] - xy[prev])) > gap_m:
            groups.append(current)
            current = []
        current.append(i)
        prev = i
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


def is_straight(pts, rms_m=STRAIGHT_RMS_M, min_points=STRAIGHT_MIN_POINTS):
    """True for points lying on a line (a piece of a flat surface); legs are round."""
    return len(pts) >= min_points and _fit_line(pts)[2] < rms_m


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
        flat = w >= wide_min_m and is_straight(g)
        centre = _centre_behind_surface(g.mean(axis=0))
        if w <= leg_max_width_m and not (flat and w > LEG_FLAT_MAX_M):
            legs.append((centre, w, g))
        if wide_min_m <= w and not flat and not is_big_round(g):
            out.append(Candidate(centre[0], centre[1], WIDE, w, len(g),
                                 len(g) >= STRONG_WIDE_POINTS))
    for i in range(len(legs)):
        for j in range(i + 1, len(legs)):
            (a, wa, ga), (b, wb, gb) = legs[i], legs[j]
            sep = math.hypot(a[0] - b[0], a[1] - b[1])
            if not pair_min_m <= sep <= pair_max_m:
                continue
            out.append(Candidate(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), PAIR,
                                 sep + wa / 2.0 + wb / 2.0, len(ga) + len(gb),
                                 min(len(ga), len(gb)) >= STRONG_LEG_POINTS))
    for c, w, g in legs:
        # a lone leg well seen and round (its other leg lost in missing beams) may start a
        # track too: its arc is no straight line
        out.append(Candidate(c[0], c[1], LEG, w, len(g),
                             len(g) >= STRONG_LEG_ALONE_POINTS and not is_straight(g)))
    return out


def detect(scan_xy, cluster_gap_m=CLUSTER_GAP_M, remove_walls=True):
    """One scan's person candidates and walls: (candidates, walls, wall mask over the sorted
    points, the sorted points)."""
    xy = sort_by_bearing(as_points(scan_xy))
    xy = xy[np.hypot(xy[:, 0], xy[:, 1]) >= MIN_RANGE_M] if len(xy) else xy
    if remove_walls:
        mask, walls = find_walls(xy)
    else:
        mask, walls = np.zeros(len(xy), dtype=bool), []
    # a removed wall point between two others separates them
    groups = clusters(xy, cluster_gap_m, split=mask)
    return person_candidates(groups), walls, mask, xy


# --- the two estimators --------------------------------------------------------------

class CentroidBaseline(object):
    """The original's person follower: the centre of mass of the points in a front window.

    update(scan_xy, time_s=None, odom_pose=None) -> PersonEstimate (kind CENTROID) or None.
    """

    def __init__(self, window_bearing_rad=math.radians(45.0), window_range_m=2.0,
                 min_range_m=MIN_RANGE_M):
        self.window_bearing_rad = window_bearing_rad
        self.window_range_m = window_range_m
        self.min_range_m = min_range_m
        self.estimate = None

    def reset(self):
        self.estimate = None

    def update(self, scan_xy, time_s=None, odom_pose=None):
        c = window_centroid(scan_xy, self.window_bearing_rad, self.window_range_m,
                            self.min_range_m)
        self.estimate = None if c is None else PersonEstimate(c[0], c[1], 0.0, 0.0, True,
                                                              0.0, CENTROID)
        return self.estimate

    def predict(self, time_s=None, odom_pose=None):
        """The latest estimate, as it was: the original had no memory of the person."""
        return self.estimate


class _Track(object):
    """One track in odom: an alpha-beta filter on position and velocity."""

    def __init__(self, z, time_s, kind, strong):
        self.p = np.array(z, dtype=float)
        self.v = np.zeros(2)
        self.seen_p = self.p.copy()  # where it was last matched
        self.last_seen_s = time_s
        self.outage_s = 0.0         # of the time since last_seen_s, how long there was no scan
        self.matches = 1
        self.strong_matches = 1 if strong else 0
        self.kind = kind

    def predicted(self, dt):
        return self.p + self.v * dt

    def correct(self, z, dt, alpha, beta):
        pred = self.predicted(dt)
        r = np.asarray(z, dtype=float) - pred
        self.p = pred + alpha * r
        if dt > 0.0:
            self.v = self.v + (beta / dt) * r
            speed = float(np.hypot(*self.v))
            if speed > MAX_PERSON_SPEED_MPS:
                self.v *= MAX_PERSON_SPEED_MPS / speed

    def looked_for_s(self, time_s):
        """How long the track has been looked for in scans and not found."""
        return time_s - self.last_seen_s - self.outage_s

    def coast(self, dt, unseen_s):
        """Move on the prediction by dt; unseen_s: time looked for and not found, this step
        included. The velocity is kept for COAST_HOLD_S of that, then fades."""
        self.p = self.predicted(dt)
        fading_s = min(dt, unseen_s - COAST_HOLD_S)
        if fading_s > 0.0:
            self.v = self.v * math.exp(-fading_s / COAST_VELOCITY_TAU_S)


class PersonTracker(object):
    """Leg clusters, walls out, one gated track that coasts through missing beams.

    update(scan_xy, time_s, odom_pose=None) -> PersonEstimate in base_link, or None before
    a track is confirmed and once it is lost. Give odom_pose always or never.
    predict(time_s, odom_pose) -> the track between scans, seen from odom_pose.
    A new track is found among up to MAX_TENTATIVE tentative tracks, one per strong
    candidate in the acquisition window, so that an obstacle that looks like a person for a
    moment does not hide the real one; the first with `confirm_scans` strong matches wins.
    After update: .candidates (this scan's, base_link), .walls, .track_odom (x, y) or None.
    """

    def __init__(self, gate_m=GATE_M, coast_s=COAST_S, confirm_scans=CONFIRM_SCANS,
                 acquire_bearing_rad=ACQUIRE_BEARING_RAD, acquire_range_m=ACQUIRE_RANGE_M,
                 min_range_m=MIN_RANGE_M, alpha=ALPHA, beta=BETA, cluster_gap_m=CLUSTER_GAP_M):
        self.gate_m, self.coast_s, self.confirm_scans = gate_m, coast_s, confirm_scans
        self.acquire_bearing_rad, self.acquire_range_m = acquire_bearing_rad, acquire_range_m
        self.min_range_m, self.alpha, self.beta = min_range_m, alpha, beta
        self.cluster_gap_m = cluster_gap_m
        self.reset()

    def reset(self):
        """Forget the track and the tentative ones."""
        self.track = None           # the confirmed _Track
        self.tentative = []         # _Tracks not confirmed yet
        self.lost = None            # (odom xy, time) where the lost track was last seen, and
                                    # the time it was lost
        self.last_time_s = None
        self.last_pose = None
        self.candidates = []
        self.walls = []
        self.estimate = None

    def reset_track(self):
        self.track = None
        self.tentative = []
        self.lost = None

    @property
    def track_odom(self):
        t = self.track
        return None if t is None else (float(t.p[0]), float(t.p[1]))

    def update(self, scan_xy, time_s, odom_pose=None):
        pose = odom_pose if odom_pose is not None else (0.0, 0.0, 0.0)
        if self.last_time_s is not None and time_s < self.last_time_s:
            self.reset()            # time went backwards: a replay or a sim reset
        if self.last_pose is not None and (
                math.hypot(pose[0] - self.last_pose[0], pose[1] - self.last_pose[1]) > ODOM_JUMP_M
                or abs(wrap_angle(pose[2] - self.last_pose[2])) > ODOM_JUMP_RAD):
            self.reset_track()      # the odometry was reset or jumped: the track is lost
        self.last_pose = tuple(pose)
        dt = 0.0 if self.last_time_s is None else time_s - self.last_time_s
        self.last_time_s = time_s
        outage_s = max(0.0, dt - OUTAGE_GAP_S)
        for t in ([self.track] if self.track is not None else []) + self.tentative:
            t.outage_s += min(outage_s, max(0.0, OUTAGE_MAX_S - t.outage_s))
        self.candidates, self.walls, _, _ = detect(scan_xy, self.cluster_gap_m)
        cands = [(c, np.array(to_parent(pose, (c.x_m, c.y_m)))) for c in self.candidates
                 if math.hypot(c.x_m, c.y_m) >= self.min_range_m]
        if self.track is not None:
            if not self._step(self.track, cands, time_s, dt):
                self.lost = (self.track.seen_p.copy(), self.track.last_seen_s, time_s)
                self.track = None
        if self.track is None:
            self._acquire(cands, pose, time_s, dt)
        if self.track is None:
            self.estimate = None
            return None
        self.estimate = self._local(self.track.p, pose, time_s)
        return self.estimate

    def predict(self, time_s, odom_pose=None):
        """The track between scans: its position predicted to time_s (no later than coast_s
        after the last scan), in the base_link of odom_pose; None when there is no track."""
        if self.track is None or self.last_time_s is None:
            return None
        pose = odom_pose if odom_pose is not None else (0.0, 0.0, 0.0)
        ahead = min(max(0.0, time_s - self.last_time_s), self.coast_s)
        return self._local(self.track.predicted(ahead), pose, time_s)

    def _step(self, track, cands, time_s, dt, used=None):
        """Match track to the nearest candidate in its gate (and correct it), or coast it.
        Returns False once it has gone unseen longer than coast_s."""
        pred = track.predicted(dt)
        gate = self.gate_m + GATE_GROWTH_MPS * (time_s - track.last_seen_s)
        best, best_cost = None, None
        for i, (c, z) in enumerate(cands):
            if used is not None and i in used:
                continue
            d = float(np.hypot(*(z - pred)))
            if d > gate:
                continue
            cost = d + (LEG_ONLY_PENALTY_M if c.kind == LEG else 0.0)
            if best_cost is None or cost < best_cost:
                best, best_cost = i, cost
        if best is None:
            if track.looked_for_s(time_s) > self.coast_s:
                return False
            track.coast(dt, track.looked_for_s(time_s))
            track.kind = COAST
            return True
        c, z = cands[best]
        track.correct(z, dt, self.alpha, self.beta)
        track.last_seen_s = time_s
        track.seen_p = track.p.copy()
        track.outage_s = 0.0
        track.kind = c.kind
        track.matches += 1
        track.strong_matches += 1 if c.strong else 0
        if used is not None:
            used.add(best)
        return True

    def _acquire(self, cands, pose, time_s, dt):
        """Carry the tentative tracks on; start one on each new strong candidate in the front
        window; confirm the first seen in confirm_scans scans, CONFIRM_STRONG times strong."""
        used = set()
        self.tentative = [t for t in self.tentative if self._step(t, cands, time_s, dt, used)]
        for i, (c, z) in enumerate(cands):
            if i in used or not c.strong or len(self.tentative) >= MAX_TENTATIVE:
                continue
            r, b = math.hypot(c.x_m, c.y_m), math.atan2(c.y_m, c.x_m)
            near_lost = self.lost is not None and time_s - self.lost[2] <= REACQUIRE_S and \
                float(np.hypot(*(z - self.lost[0]))) <= min(
                    REACQUIRE_MAX_M, REACQUIRE_M + REACQUIRE_WALK_MPS * (time_s - self.lost[1]))
            if not near_lost and (abs(wrap_angle(b)) > self.acquire_bearing_rad
                                  or r > self.acquire_range_m):
                continue
            if any(float(np.hypot(*(z - t.p))) <= self.gate_m for t in self.tentative):
                continue
            self.tentative.append(_Track(z, time_s, c.kind, c.strong))
        ready = [t for t in self.tentative if t.matches >= self.confirm_scans
                 and t.strong_matches >= CONFIRM_STRONG]
        if ready:
            # the nearest to the robot among those ready
            self.track = min(ready, key=lambda t: float(np.hypot(*(t.p - np.array(pose[:2])))))
            self.tentative = []
            self.lost = None

    def _local(self, p_odom, pose, time_s):
        t = self.track
        local = to_local(pose, p_odom)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        vx, vy = c * t.v[0] + s * t.v[1], -s * t.v[0] + c * t.v[1]
        unseen = max(0.0, time_s - t.last_seen_s)
        seen = t.last_seen_s == self.last_time_s
        return PersonEstimate(float(local[0]), float(local[1]), float(vx), float(vy), seen,
                              float(unseen), t.kind if seen else COAST)
