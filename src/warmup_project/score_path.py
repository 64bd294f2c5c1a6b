"""The geometry a scored path is measured with: twist from poses, sides and corners, the
world's surfaces. Pure: no rospy; arrays in, arrays out. The scorer (score.py) computes its
figures with these; a test or tool can call them on any path.

    v, w = rates_from_poses(t, x, y, yaw)                     # when the twist is not known
    sides, corners_rad = segment_path(t, x, y, yaw, v, w)    # straight sides, turns between
    gap_m, direction_rad = nearest_surface(x, y, segments, obstacles)
    heading_error_to_line(yaw, direction_rad)                 # 0: along the surface

How a path is cut into sides and corners (`segment_path`): each pose sample is
*turning* when |yaw rate| >= turn_rate_radps, *straight* when it is not turning
and the speed is >= moving_mps, else *still*. A run of straight samples whose
chord is at least min_side_m long is a candidate side, heading the way its chord
points. Consecutive candidates whose headings differ by less than min_corner_deg
are one side (a pause, a wobble of the heading hold, a stale-data stop do not
make corners). A shorter run goes on the side before it when the yaw has kept
within min_corner_deg of the side's since it ended and the run moves on its way
(a side that stops short of its end and creeps on, slowed by something near it),
or else begins the side after it when it leads into it the same way (a side that
sets off, stops and goes on); other short runs are part of a corner. Between two
sides lies a corner: its angle is the difference of the sides' headings, taken
with the number of whole turns that the yaw actually turned through (so a 270
degree turn the wrong way is not called 90). A corner point is where the two
sides' lines cross (`line_intersection`; the scorer takes the mean position of
the turn when the lines are near parallel).
"""
import math
from collections import namedtuple

import numpy as np

# --- segmentation thresholds (defaults of segment_path and of score.ScoreConfig) ----------
TURN_RATE_RADPS = 0.3      # |yaw rate| at or above this: the robot is turning
MOVING_MPS = 0.02          # |speed| at or above this (and not turning): driving straight
MIN_SIDE_M = 0.15          # a straight shorter than this is part of a corner
MIN_CORNER_DEG = 30.0      # a heading change smaller than this joins two straights
PARALLEL_SIN = math.sin(math.radians(20.0))  # below: two side lines do not cross cleanly
RATE_WINDOW_S = 0.4        # rates from poses alone: centred difference over this window
NEAR_ZERO = 1e-9           # below this a length, a time span or a weight is zero

Side = namedtuple('Side', 'i0 i1 heading_rad start_xy end_xy')
Side.__doc__ = """A straight side: sample indices [i0, i1], chord heading, chord end points
(a side that went on after a stop ends on its chord's line, as far as the path went along it)."""


# --- rates from poses ----------------------------------------------------------------

def rates_from_poses(t, x, y, yaw, window_s=RATE_WINDOW_S):
    """(linear, angular) at each sample from the poses alone: forward speed (signed, m/s) and
    yaw rate (rad/s), each a centred difference over window_s.

    Robust to what real odometry does: a pose repeated over several messages (the Neato's
    20 Hz odometry holds about 7 distinct poses a second) is kept once, at its first
    stamp, and the window spans several of them, so rates neither spike nor drop to zero.
    """
    t, x, y = np.asarray(t, float), np.asarray(x, float), np.asarray(y, float)
    yaw_u = np.unwrap(np.asarray(yaw, float))
    n = len(t)
    if n < 2 or t[-1] - t[0] <= NEAR_ZERO:
        return np.zeros(n), np.zeros(n)
    changed = np.ones(n, dtype=bool)
    changed[1:] = (np.diff(x) != 0.0) | (np.diff(y) != 0.0) | (np.diff(yaw_u) != 0.0)
    changed[-1] = True
    # keep a sample where the pose changed, and the last of each repeated run (where it
    # was last seen unchanged), so standing still stays still
    keep = changed.copy()
    keep[:-1] |= changed[1:]
    _, first = np.unique(t[keep], return_index=True)
    tk = t[keep][first]
    xk, yk, ak = x[keep][first], y[keep][first], yaw_u[keep][first]
    half = 0.5 * window_s
    lo, hi = np.maximum(t - half, t[0]), np.minimum(t + half, t[-1])
    span = np.maximum(hi - lo, NEAR_ZERO)
    vx = (np.interp(hi, tk, xk) - np.interp(lo, tk, xk)) / span
    vy = (np.interp(hi, tk, yk) - np.interp(lo, tk, yk)) / span
    w = (np.interp(hi, tk, ak) - np.interp(lo, tk, ak)) / span
    heading = np.interp(t, tk, ak)
    v = vx * np.cos(heading) + vy * np.sin(heading)
    return v, w


# --- world geometry, as arrays ------------------------------------------------------

def nearest_surface(x, y, segments=None, obstacles=None):
    """For each point, the distance to the nearest wall segment or obstacle surface, and the
    direction of that surface (rad, along the wall; tangent for an obstacle).

    x, y: arrays (N,); segments (M, 4) x1 y1 x2 y2; obstacles (K, 3) x y r.
    Returns (distance_m (N,), direction_rad (N,)); inf / NaN where there is nothing.
    """
    px = np.asarray(x, dtype=float).reshape(-1, 1)
    py = np.asarray(y, dtype=float).reshape(-1, 1)
    n = px.shape[0]
    best = np.full(n, np.inf)
    direction = np.full(n, np.nan)
    seg = np.zeros((0, 4)) if segments is None else np.asarray(segments, float).reshape(-1, 4)
    obs = np.zeros((0, 3)) if obstacles is None else np.asarray(obstacles, float).reshape(-1, 3)
    if len(seg):
        ax, ay = seg[:, 0][None, :], seg[:, 1][None, :]
        ex, ey = (seg[:, 2] - seg[:, 0])[None, :], (seg[:, 3] - seg[:, 1])[None, :]
        len2 = np.maximum(ex * ex + ey * ey, NEAR_ZERO)
        u = np.clip(((px - ax) * ex + (py - ay) * ey) / len2, 0.0, 1.0)
        d = np.hypot(ax + u * ex - px, ay + u * ey - py)               # (N, M)
        j = np.argmin(d, axis=1)
        rows = np.arange(n)
        best = d[rows, j]
        direction = np.arctan2(seg[j, 3] - seg[j, 1], seg[j, 2] - seg[j, 0])
    if len(obs):
        dc = np.hypot(px - obs[:, 0][None, :], py - obs[:, 1][None, :])
        d = dc - obs[:, 2][None, :]
        j = np.argmin(d, axis=1)
        rows = np.arange(n)
        closer = d[rows, j] < best
        radial = np.arctan2(py[:, 0] - obs[j, 1], px[:, 0] - obs[j, 0])
        best = np.where(closer, d[rows, j], best)
        direction = np.where(closer, radial + 0.5 * math.pi, direction)
    return best, direction


def heading_error_to_line(yaw_rad, line_dir_rad):
    """|angle| between a heading and an undirected line, in [0, pi/2]."""
    e = np.abs((np.asarray(yaw_rad) - np.asarray(line_dir_rad)) % math.pi)
    return np.minimum(e, math.pi - e)


# --- segmentation -------------------------------------------------------------------

def label_samples(v, w, turn_rate_radps=TURN_RATE_RADPS, moving_mps=MOVING_MPS):
    """Per sample: 'turn', 'straight' or 'still' (see the module docstring)."""
    v, w = np.abs(np.asarray(v, float)), np.abs(np.asarray(w, float))
    labels = np.full(len(v), 'still', dtype=object)
    labels[v >= moving_mps] = 'straight'
    labels[w >= turn_rate_radps] = 'turn'
    return labels


def true_runs(mask):
    """[(i0, i1)] inclusive index ranges where mask is true."""
    idx = np.flatnonzero(mask)
    if not len(idx):
        return []
    breaks = np.flatnonzero(np.diff(idx) > 1)
    starts = np.concatenate(([idx[0]], idx[breaks + 1]))
    ends = np.concatenate((idx[breaks], [idx[-1]]))
    return list(zip(starts.tolist(), ends.tolist()))


def turn_between(yaw_u, heading_a, i_a, heading_b, i_b):
    """The signed turn from heading a (a side ending at i_a) to heading b (starting at i_b):
    their wrapped difference plus the whole turns the unwrapped yaw went through."""
    wrapped = (heading_b - heading_a + math.pi) % (2.0 * math.pi) - math.pi
    turned = yaw_u[i_b] - yaw_u[i_a]
    whole = round((turned - wrapped) / (2.0 * math.pi))
    return wrapped + 2.0 * math.pi * whole


def _along(side, x, y):
    """How far (x, y) lies along side's heading from its start."""
    return (x - side.start_xy[0]) * math.cos(side.heading_rad) + \
        (y - side.start_xy[1]) * math.sin(side.heading_rad)


def _yaw_kept(yaw_u, i_from, i_to, ref, min_corner_deg):
    """True when the yaw over samples i_from..i_to stays within min_corner_deg of its value
    at sample ref."""
    turned = np.abs(yaw_u[i_from:i_to + 1] - yaw_u[ref])
    return float(turned.max()) < math.radians(min_corner_deg)


def _goes_on(side, ref, x, y, yaw_u, i, min_corner_deg):
    """True when the path at sample i lies further along side's heading than its end, and
    the yaw has stayed within min_corner_deg of where it was at sample ref (where the side's
    own run ended) all the way: the side goes on after a stop. Judged from ref, not from the
    last run it took in, so short runs cannot add up to a corner."""
    return _along(side, x[i], y[i]) > _along(side, *side.end_xy) and \
        _yaw_kept(yaw_u, ref, i, ref, min_corner_deg)


def _leads_in(run, start, x, y, yaw_u, min_corner_deg):
    """True when a short run that began at sample start leads into run: it lies behind run's
    start on its way, and the yaw stayed within min_corner_deg of run's from start on."""
    return _along(run, x[start], y[start]) < 0.0 and \
        _yaw_kept(yaw_u, start, run.i0, run.i0, min_corner_deg)


def segment_path(t, x, y, yaw, v, w, turn_rate_radps=TURN_RATE_RADPS, moving_mps=MOVING_MPS,
                 min_side_m=MIN_SIDE_M, min_corner_deg=MIN_CORNER_DEG):
    """Cut a path into straight sides and the corners between them.

    Returns (sides, corners_rad): sides a list of Side; corners_rad the signed turn between
    consecutive sides (len(sides) - 1 values).
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    yaw_u = np.unwrap(np.asarray(yaw, float))
    labels = label_samples(v, w, turn_rate_radps, moving_mps)
    candidates, refs = [], []   # refs: the sample each candidate's own run ended at
    pending = None              # the last short run no side took (it may begin the next)
    for i0, i1 in true_runs(labels == 'straight'):
        # a twist sample says how the robot moves at that instant: the pose one sample
        # before a run is where the motion began, the one after is where it ended
        i0, i1 = max(i0 - 1, 0), min(i1 + 1, len(x) - 1)
        dx, dy = x[i1] - x[i0], y[i1] - y[i0]
        if math.hypot(dx, dy) >= min_side_m:
            run = Side(i0, i1, math.atan2(dy, dx), (x[i0], y[i0]), (x[i1], y[i1]))
            if pending is not None and _leads_in(run, pending, x, y, yaw_u, min_corner_deg):
                # the side began with the short run, before a stop (the robot set off,
                # slowed by something near it, stopped and went on)
                p0 = pending
                run = Side(p0, i1, math.atan2(y[i1] - y[p0], x[i1] - x[p0]), (x[p0], y[p0]),
                           (x[i1], y[i1]))
            candidates.append(run)
            refs.append(i1)
            pending = None
        elif candidates and _goes_on(candidates[-1], refs[-1], x, y, yaw_u, i1, min_corner_deg):
            # the side, on its own line, as far as the run went along it
            prev = candidates[-1]
            d = _along(prev, x[i1], y[i1])
            end = (prev.start_xy[0] + d * math.cos(prev.heading_rad),
                   prev.start_xy[1] + d * math.sin(prev.heading_rad))
            candidates[-1] = Side(prev.i0, i1, prev.heading_rad, prev.start_xy, end)
            pending = None      # a short run before this one lies before the side's end
        else:
            pending = i0
    min_corner = math.radians(min_corner_deg)
    sides = []
    for c in candidates:
        if sides:
            prev = sides[-1]
            if abs(turn_between(yaw_u, prev.heading_rad, prev.i1, c.heading_rad, c.i0)) \
                    < min_corner:
                dx, dy = x[c.i1] - x[prev.i0], y[c.i1] - y[prev.i0]
                sides[-1] = Side(prev.i0, c.i1, math.atan2(dy, dx), prev.start_xy,
                                 (x[c.i1], y[c.i1]))
                continue
        sides.append(c)
    corners = [turn_between(yaw_u, a.heading_rad, a.i1, b.heading_rad, b.i0)
               for a, b in zip(sides[:-1], sides[1:])]
    return sides, corners


def line_intersection(p, heading_p, q, heading_q):
    """Where the line through p along heading_p crosses the line through q along heading_q,
    or None when they are near parallel."""
    dpx, dpy = math.cos(heading_p), math.sin(heading_p)
    dqx, dqy = math.cos(heading_q), math.sin(heading_q)
    denom = dpx * dqy - dpy * dqx
    if abs(denom) < PARALLEL_SIN:
        return None
    s = ((q[0] - p[0]) * dqy - (q[1] - p[1]) * dqx) / denom
    return (p[0] + s * dpx, p[1] + s * dpy)

