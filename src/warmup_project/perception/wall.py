"""The nearest wall in a Neato scan: RANSAC on the nearest returns, least squares on the inliers.

Pure numpy, no rospy. Everything is in base_link (x forward, y left), metres and radians.

    finder = WallFinder()
    wall = finder.compute(scan.xy)                     # the nearest wall anywhere, or None
    left = finder.compute(scan.xy, sector_rad=SIDE_SECTORS['left'])   # only the left side
    ahead = free_ahead_m(scan.xy, half_width_m=0.22)   # how far the robot can drive straight

The nearest wall: take the nearest return (the seed), the returns within
`neighbourhood_m` of it (more for a far seed), and look for the line through the seed that most of
them lie on (RANSAC over pairs of points, each hypothesis forced to pass near the
seed); refit it by total least squares on its inliers. A lone speck that no line
passes through is skipped and the next nearest return tried. Missing beams (70-80 %
of them, in runs) only thin the points; the fit needs `min_inliers` of them.

WallEstimate fields:
  side         'left' / 'right' (the foot of the perpendicular from base_link's origin is
               on that side), 'front' (the foot within +-front_half_angle_rad of the heading)
               or 'back' (within that of straight behind)
  distance_m   perpendicular distance from base_link's origin to the fitted line
  angle_rad    the wall's direction relative to the robot's heading, in [-pi/2, pi/2):
               0 = parallel; negative = the wall's far end lies to the robot's right of
               the heading (the robot points into a left wall, or away from a right one)
  start_xy, end_xy   the fitted segment (inliers projected on the line); end is the
               forward end (direction oriented along +x)
  nearest_xy   the nearest inlier return
  foot_xy      the foot of the perpendicular from the origin on the line
  inliers      number of returns on the line
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import fit_line, wrap_half_turn

WallEstimate = namedtuple('WallEstimate', 'side distance_m angle_rad start_xy end_xy nearest_xy '
                                          'foot_xy inliers')

LEFT, RIGHT, FRONT, BACK = 'left', 'right', 'front', 'back'
SIDE_SIGN = {LEFT: 1.0, RIGHT: -1.0}

# Bearing sectors (min, max) in base_link for "the wall on this side"
SIDE_SECTORS = {LEFT: (math.radians(10.0), math.radians(170.0)),
                RIGHT: (math.radians(-170.0), math.radians(-10.0))}

DEFAULT_NEIGHBOURHOOD_M = 0.8   # returns this close to the seed take part in the fit...
NEIGHBOURHOOD_PER_RANGE = 0.8   # ...or this times the seed's range, if larger (beams spread
                                # with range: a far wall holds fewer returns per metre)
DEFAULT_INLIER_M = 0.03         # a return this close to the line is on it
DEFAULT_MIN_INLIERS = 6         # fewer than this on the line: no wall there
DEFAULT_HYPOTHESES = 60         # RANSAC line hypotheses per seed
DEFAULT_MAX_SEEDS = 6           # nearest returns tried as seeds before giving up
DEFAULT_MAX_RANGE_M = 3.0       # returns farther than this are ignored
DEFAULT_FRONT_HALF_ANGLE_RAD = math.radians(45.0)
DEFAULT_MEMORY_S = 0.5          # a follower fits the returns of this long of scans (2 to 3
                                # Neato scans: several times the returns of one, and little
                                # odometry drift); see perception/scan_memory.py
DEFAULT_SEED = 7                # RANSAC's random stream: fixed, so a scan gives one answer
PARALLEL_EPS = 1e-9


def in_sector(xy, sector_rad):
    """Mask of the points whose bearing lies in sector (min, max); wrapping allowed."""
    lo, hi = sector_rad
    bearing = np.arctan2(xy[:, 1], xy[:, 0])
    width = (hi - lo) % (2.0 * math.pi)
    if hi - lo >= 2.0 * math.pi:
        width = 2.0 * math.pi
    return ((bearing - lo) % (2.0 * math.pi)) <= width


def point_line_distance(xy, c, direction):
    """Perpendicular distances of points to the line through c along unit direction."""
    d = xy - c
    return np.abs(d[:, 0] * direction[1] - d[:, 1] * direction[0])


def line_estimate(inlier_xy, c, direction, front_half_angle_rad=DEFAULT_FRONT_HALF_ANGLE_RAD):
    """A WallEstimate for a fitted line (centroid c, unit direction) and its inlier points."""
    direction = np.asarray(direction, dtype=float)
    if direction[0] < 0.0 or (abs(direction[0]) < PARALLEL_EPS and direction[1] < 0.0):
        direction = -direction         # orient along +x so that `end` is the forward end
    t = (inlier_xy - c).dot(direction)
    start = c + direction * t.min()
    end = c + direction * t.max()
    foot = c - direction * c.dot(direction)
    distance = float(np.hypot(foot[0], foot[1]))
    foot_bearing = math.atan2(foot[1], foot[0])
    if abs(foot_bearing) < front_half_angle_rad:
        side = FRONT
    elif abs(foot_bearing) > math.pi - front_half_angle_rad:
        side = BACK
    else:
        side = LEFT if foot[1] > 0.0 else RIGHT
    nearest = inlier_xy[np.argmin(np.hypot(inlier_xy[:, 0], inlier_xy[:, 1]))]
    angle = wrap_half_turn(math.atan2(direction[1], direction[0]))
    return WallEstimate(side, distance, angle, tuple(start), tuple(end), tuple(nearest),
                        tuple(foot), int(len(inlier_xy)))


class WallFinder(object):
    """Finds the nearest wall in a set of points (base_link); compute() is pure and repeatable."""

    def __init__(self, neighbourhood_m=DEFAULT_NEIGHBOURHOOD_M, inlier_m=DEFAULT_INLIER_M,
                 min_inliers=DEFAULT_MIN_INLIERS, hypotheses=DEFAULT_HYPOTHESES,
                 max_seeds=DEFAULT_MAX_SEEDS, max_range_m=DEFAULT_MAX_RANGE_M,
                 front_half_angle_rad=DEFAULT_FRONT_HALF_ANGLE_RAD, seed=DEFAULT_SEED):
        if min_inliers < 2:
            raise ValueError('min_inliers must be at least 2, got %r' % min_inliers)
        self.neighbourhood_m = neighbourhood_m
        self.inlier_m = inlier_m
        self.min_inliers = int(min_inliers)
        self.hypotheses = int(hypotheses)
        self.max_seeds = int(max_seeds)
        self.max_range_m = max_range_m
        self.front_half_angle_rad = front_half_angle_rad
        self.seed = seed

    def compute(self, xy, sector_rad=None):
        """The nearest wall among the points (optionally only in a bearing sector), or None."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        if len(xy):
            xy = xy[np.all(np.isfinite(xy), axis=1)]
        r = np.hypot(xy[:, 0], xy[:, 1])
        keep = r <= self.max_range_m
        if sector_rad is not None:
            keep &= in_sector(xy, sector_rad)
        xy, r = xy[keep], r[keep]
        if len(xy) < self.min_inliers:
            return None
        rng = np.random.default_rng(self.seed)
        tried = np.zeros(len(xy), dtype=bool)
        order = np.argsort(r, kind='stable')
        for _ in range(self.max_seeds):
            untried = order[~tried[order]]
            if not len(untried):
                break
            seed_index = untried[0]
            fit = self._fit_around(xy, xy[seed_index], rng)
            if fit is not None:
                return fit
            # a speck: skip it and whatever lies within the inlier band around it
            tried |= np.hypot(*(xy - xy[seed_index]).T) <= self.inlier_m
            tried[seed_index] = True
        return None

    def _fit_around(self, xy, seed_xy, rng):
        radius = max(self.neighbourhood_m, NEIGHBOURHOOD_PER_RANGE * math.hypot(*seed_xy))
        near = xy[np.hypot(*(xy - seed_xy).T) <= radius]
        n = len(near)
        if n < self.min_inliers:
            return None
        # every hypothesis is a line through the seed and another neighbour (plus pairs, so a
        # seed a little off the wall by noise is still caught)
        others = rng.integers(0, n, size=self.hypotheses)
        anchors = np.where(np.arange(self.hypotheses) % 2 == 0, -1,
                           rng.integers(0, n, size=self.hypotheses))
        p = np.where(anchors[:, None] < 0, seed_xy[None, :], near[np.maximum(anchors, 0)])
        q = near[others]
        d = q - p
        length = np.hypot(d[:, 0], d[:, 1])
        ok = length > 2.0 * self.inlier_m
        if not np.any(ok):
            return None
        p, d = p[ok], d[ok] / length[ok, None]
        # distance of every neighbour to every hypothesis: (H, n)
        rel = near[None, :, :] - p[:, None, :]
        dist = np.abs(rel[:, :, 0] * d[:, None, 1] - rel[:, :, 1] * d[:, None, 0])
        seed_dist = np.abs((seed_xy[0] - p[:, 0]) * d[:, 1] - (seed_xy[1] - p[:, 1]) * d[:, 0])
        counts = np.sum(dist <= self.inlier_m, axis=1)
        counts[seed_dist > 2.0 * self.inlier_m] = 0    # the wall must pass by the seed
        best = int(np.argmax(counts))
        if counts[best] < self.min_inliers:
            return None
        inliers = near[dist[best] <= self.inlier_m]
        c, direction, _ = fit_line(inliers)
        # one refinement: inliers of the refitted line, fitted again
        refined = near[point_line_distance(near, c, direction) <= self.inlier_m]
        if len(refined) >= self.min_inliers:
            inliers = refined
            c, direction, _ = fit_line(inliers)
        return line_estimate(inliers, c, direction, self.front_half_angle_rad)


def free_ahead_m(xy, half_width_m, max_m=float('inf')):
    """How far ahead (along +x) the nearest return in the strip |y| <= half_width_m lies.

    Returns max_m when the strip is empty.
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    mask = (xy[:, 0] > 0.0) & (np.abs(xy[:, 1]) <= half_width_m)
    if not np.any(mask):
        return max_m
    return float(min(max_m, xy[mask, 0].min()))


def line_crossing_ahead_m(wall, half_width_m, reach_m):
    """Where a fitted wall crosses the robot's heading (x at y = 0), if it blocks the way.

    The wall must cross ahead of the robot (x > 0) and its segment, stretched by reach_m
    at both ends, must reach the strip |y| <= half_width_m: a line seen off to one side
    through missing beams still counts as blocking the strip it is heading into.
    Returns inf when the wall does not block the way.
    """
    if wall is None:
        return float('inf')
    (x1, y1), (x2, y2) = wall.start_xy, wall.end_xy
    dy = y2 - y1
    if abs(dy) < PARALLEL_EPS:
        return float('inf')
    t = -y1 / dy
    x = x1 + t * (x2 - x1)
    seg = math.hypot(x2 - x1, dy)
    stretch = (reach_m + half_width_m) / seg if seg > PARALLEL_EPS else 0.0
    if x <= 0.0 or t < -stretch or t > 1.0 + stretch:
        return float('inf')
    return x


# wall following looks for a wall across its heading within this half-angle of the heading
DEFAULT_AHEAD_SECTOR_RAD = 0.6

WallView = namedtuple('WallView', 'side_wall ahead_m front_wall across')
WallView.__doc__ = """What wall following sees in one scan: side_wall (the fit on the followed
side, or None), ahead_m (free distance along the heading), front_wall (the fit in the sector
ahead, or None) and across (front_wall if it lies across the way, else None)."""


def look(finder, xy, side, half_width_m, ahead_sector_rad=DEFAULT_AHEAD_SECTOR_RAD):
    """The walls around a robot following the wall on `side` (LEFT or RIGHT), from points in
    base_link: a WallView. The free distance ahead is the nearer of the nearest return in
    the strip |y| <= half_width_m and where a fitted wall crosses the heading."""
    front_wall = finder.compute(xy, sector_rad=(-ahead_sector_rad, ahead_sector_rad))
    ahead = min(free_ahead_m(xy, half_width_m),
                line_crossing_ahead_m(front_wall, half_width_m, half_width_m))
    side_wall = finder.compute(xy, sector_rad=SIDE_SECTORS[side])
    if side_wall is not None and side_wall.side not in (side, FRONT):
        side_wall = None        # a wall behind, or across on the other side: not this one
    across = front_wall if front_wall is not None and front_wall.side == FRONT else None
    return WallView(side_wall, ahead, front_wall, across)
