"""Straight runs (walls, box faces) in one scan's points, by a deterministic RANSAC. Pure.

find_walls(xy) -> (mask of wall points, [Wall]): straight runs of points (a line through them
within WALL_TOL_M, at least WALL_MIN_POINTS points spanning WALL_MIN_LENGTH_M, no gap over
WALL_MAX_GAP_M unless it spans at most WALL_MAX_GAP_RAD seen from the laser) are found over
pairs of scan points and removed, together with the points on their extension up to
WALL_EXTEND_M beyond the run's ends (a wall seen through missing beams). The person tracker
(perception.person_tracker) takes them out before it looks for legs.
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import fit_line
from warmup_project.neato import LASER_X_M, LASER_Y_M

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
PIECE_GAP_M = 0.10                  # a run's points further apart than this are two pieces...
PIECE_MAX_M = 0.20                  # ...and a run of LEGS_IN_LINE pieces no longer than this
LEGS_IN_LINE = 2                    # (a leg, seen obliquely) is a person's two legs in line
                                    # (a stride spans up to 0.7 m), not a wall
WALL_REFITS = 6                     # of those that pass the cheap test, at most this many refitted
CHEAP_TEST_CHUNK = 12               # hypotheses put to the cheap test at once, in order: the
                                    # first few usually hold the wall (all 60 cost twice as much)
SPAN_SLACK_M = 0.05                 # a hypothesis whose inliers span less than a wall's length
                                    # by more than this is not checked
# Where the beams start, in base_link: points are ordered by their bearing from here, so that
# a near thing and the wall behind it do not interleave (their bearings from base_link's
# origin differ, the laser's own do not).
SENSOR_XY = (LASER_X_M, LASER_Y_M)

Wall = namedtuple('Wall', 'start end points')
Wall.__doc__ = """A straight run of points: its end points (x, y) in base_link, point count."""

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
        inlier = dist <= tol_m
        support = np.sum(inlier, axis=0)
        # the inliers' extent along each line: one shorter than a wall cannot hold a wall's
        # run (the refit may turn the line a little: SPAN_SLACK_M of slack)
        best = np.argsort(-support, kind='stable')[:WALL_TRIES]
        best = best[support[best] >= min_points]
        found = _first_wall(pts, inlier, d, length, best, tol_m, min_length_m, min_points,
                            max_gap_m)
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


def _first_wall(pts, inlier, d, length, best, tol_m, min_length_m, min_points, max_gap_m):
    """The wall of the first hypothesis (in the order of best) that holds one, refitted, or
    None: they are put to the cheap test (_may_hold_run) CHEAP_TEST_CHUNK at a time, in
    order (a test of one hypothesis does not depend on the others; small arrays cost numpy's
    call more than their size, so not one at a time either), WALL_REFITS at most of those
    that pass are refitted, and one whose inliers a hypothesis before it had is not tried
    again."""
    if len(best) == 0:
        return None
    tried = set()
    for lo in range(0, len(best), CHEAP_TEST_CHUNK):
        chunk = best[lo:lo + CHEAP_TEST_CHUNK]
        along = pts @ (d[chunk] / length[chunk, None]).T          # (m, len(chunk))
        possible = _may_hold_run(pts, inlier[:, chunk], along, min_length_m - SPAN_SLACK_M,
                                 min_points, max_gap_m)
        for h in chunk[possible]:
            key = inlier[:, h].tobytes()
            if key in tried:
                continue            # the same inliers as a line already tried
            if len(tried) >= WALL_REFITS:
                return None
            tried.add(key)
            found = _wall_run(pts, inlier[:, h], tol_m, min_length_m, min_points, max_gap_m)
            if found is not None:
                return found
    return None


def _may_hold_run(pts, inlier, along, min_length_m, min_points, max_gap_m,
                  max_gap_rad=WALL_MAX_GAP_RAD, origin=SENSOR_XY):
    """For every line hypothesis (columns of inlier and along, its points' positions on it),
    whether its inliers hold a gap-limited run (as _wall_runs joins them) of min_points
    points spanning min_length_m: the cheap test of all hypotheses at once before the
    refit of the few that pass."""
    m, h = inlier.shape
    if m < 2 or h == 0:
        return np.zeros(h, dtype=bool)
    order = np.argsort(np.where(inlier, along, np.inf), axis=0, kind='stable')
    cols = np.arange(h)[None, :]
    t = along[order, cols]                      # (plain indexing: take_along_axis's own
    ok = inlier[order, cols]                    # cost is more than these arrays')
    bearing = np.arctan2(pts[:, 1] - origin[1], pts[:, 0] - origin[0])[order]
    step_rad = np.abs((bearing[1:] - bearing[:-1] + math.pi) % (2.0 * math.pi) - math.pi)
    joined = ok[1:] & ((t[1:] - t[:-1] <= max_gap_m) | (step_rad <= max_gap_rad))
    # the index where each point's run starts: the last break at or before it
    idx = np.broadcast_to(np.arange(m)[:, None], (m, h))
    start = np.where(np.vstack((np.ones((1, h), dtype=bool), ~joined)), idx, 0)
    start = np.maximum.accumulate(start, axis=0)
    t_start = t[start, cols]
    count = idx - start + 1
    span = np.where(ok, t - t_start, 0.0)
    return np.any(ok & (count >= min_points) & (span >= min_length_m), axis=0)


def _wall_runs(pts, t, max_gap_m, max_gap_rad=WALL_MAX_GAP_RAD, origin=SENSOR_XY):
    """Index runs of points sorted along a line (positions t): a step joins a run when it is
    at most max_gap_m long, or spans at most max_gap_rad seen from the laser."""
    if len(t) == 0:
        return []
    b = np.arctan2(pts[:, 1] - origin[1], pts[:, 0] - origin[0])
    step_rad = np.abs((b[1:] - b[:-1] + math.pi) % (2.0 * math.pi) - math.pi)
    joined = (t[1:] - t[:-1] <= max_gap_m) | (step_rad <= max_gap_rad)
    breaks = np.nonzero(~joined)[0]
    starts = np.concatenate(([0], breaks + 1))
    ends = np.concatenate((breaks + 1, [len(t)]))
    return list(zip(starts, ends))


def _legs_in_line(t):
    """True for a run (sorted positions t along its line) made of at most LEGS_IN_LINE
    pieces each no longer than a leg: two legs mid-stride, not a wall."""
    breaks = np.nonzero(t[1:] - t[:-1] > PIECE_GAP_M)[0]
    starts = np.concatenate(([0], breaks + 1))
    ends = np.concatenate((breaks, [len(t) - 1]))
    return len(starts) <= LEGS_IN_LINE and bool(np.all(t[ends] - t[starts] <= PIECE_MAX_M))


def _wall_run(pts, inlier, tol_m, min_length_m, min_points, max_gap_m):
    """The longest gap-limited run of a line's inliers, refitted; None if it is no wall."""
    sel = np.nonzero(inlier)[0]
    centre, direction, _ = fit_line(pts[sel])
    t = (pts[sel] - centre) @ direction
    order = np.argsort(t)
    best = None
    for i0, i1 in _wall_runs(pts[sel[order]], t[order], max_gap_m):
        run = sel[order[i0:i1]]
        span = t[order[i1 - 1]] - t[order[i0]]
        if len(run) >= min_points and span >= min_length_m and \
                not _legs_in_line(t[order[i0:i1]]):
            if best is None or len(run) > len(best):
                best = run
    if best is None:
        return None
    centre, direction, _ = fit_line(pts[best])
    rel = pts - centre
    t = rel @ direction
    off = np.abs(rel @ np.array([-direction[1], direction[0]]))
    t_best = t[best]
    lo, hi = t_best.min(), t_best.max()
    members = (off <= tol_m) & (t >= lo - max_gap_m) & (t <= hi + max_gap_m)
    members[best] = True
    return members, centre, direction, float(t[members].min()), float(t[members].max())
