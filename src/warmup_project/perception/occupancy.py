"""A local occupancy grid in odom that moves with the robot: what the laser has seen lately.

Pure numpy, no rospy. Poses are (x, y, yaw) in odom; metres and radians.

    grid = LocalGrid()                                  # 8 m square, 0.05 m cells
    grid.update(robot_pose_odom, neato.LASER_POSE, ranges, angle_min_rad, angle_increment_rad)
    blocked = grid.inflated(neato.ROBOT_RADIUS_M + margin_m)   # (n, n) bool, indexed [ix, iy]
    ix, iy = grid.world_to_cell((x, y))

The window: a square of size_m with cells of resolution_m, on a lattice fixed in odom (cell
(i, j) of the lattice covers [i, i + 1) * resolution_m in x and [j, j + 1) * resolution_m in y).
When the robot is more than recentre_margin_m (default 1 m) from the window's centre, along x
or y, the window is moved, by whole cells, to centre on it: the cells that stay keep their
values and their place in odom, those that fall off are forgotten, the new ones are unknown. So
memory is bounded (160 x 160 cells by default) and a cell index is only valid until the next
update: keep paths in odom, and look their cells up again.

Each cell holds the log-odds of being occupied (0: unknown). For each beam with a return:
  the cells along the ray from the laser, up to half a cell short of the return and no further
  than clear_range_m (default 2.5 m), are seen free: miss_logodds (default -0.4) is added, once
  per scan however many rays cross the cell (far rays clear nothing: a 1 degree beam is wider
  than a cell beyond 3 m, and from afar it grazes the edges of what it passes, so a gap seen
  shut from near by wore open again from across the room);
  the cell of the return is seen occupied: hit_logodds (default +0.85) is added, and a cell hit
  in this scan is not also cleared by it (a ray grazing a wall crosses its neighbours' cells);
and the values are clamped to [min_logodds, max_logodds] (default [-2.0, 2.3]) so that a cell
can change its mind: an occupied cell at the clamp, seen free in 5 scans (1 s of the Neato's 5 Hz
laser), drops below occupied_logodds again. That is how a person who walks through fades.
A cell is occupied above occupied_logodds (default 0.5: one hit is enough, as it should be for
avoidance), free below free_logodds (default -0.3), unknown in between.

A missing beam clears nothing: 0.0 (what the Neato sends), NaN, inf, a range nearer than
neato.MIN_VISIBLE_RANGE_M (the real laser sees nothing there) or beyond range_max_m. The Neato
drops beams on dark and shiny surfaces, in runs; a missing beam is not free space.

Rays are traced by sampling them every half cell, all at once in one (beams, samples) numpy
array, each ray cut where it leaves the window and its samples past its end repeating its end
(no masks): 361 beams of up to 5 m are some 70,000 samples, a few ms per scan.

distance_to_occupied() is the Euclidean distance transform of the occupied cells, in metres
(cell centre to the nearest occupied cell's centre; inf where nothing is occupied), by
scipy.ndimage when scipy is importable, else by an exact two-pass numpy version; inflated(r) is
the cells within r of an occupied one.
"""
import math

import numpy as np

from warmup_project import neato
from warmup_project.geometry import compose

try:
    from scipy import ndimage as _ndimage
except ImportError:             # scipy is not in package.xml: the numpy version then
    _ndimage = None

SIZE_M = 8.0
RESOLUTION_M = 0.05
RECENTRE_MARGIN_M = 1.0
HIT_LOGODDS = 0.85              # log(0.7 / 0.3): a return makes a cell 70 % occupied
MISS_LOGODDS = -0.4             # log(0.4 / 0.6): a ray through it, 40 %
MIN_LOGODDS = -2.0
MAX_LOGODDS = 2.3               # 5 scans seen free take it below OCCUPIED_LOGODDS
OCCUPIED_LOGODDS = 0.5
FREE_LOGODDS = -0.3
RAY_STEP_CELLS = 0.5            # two samples a cell: only cells a ray clips at a corner are missed
FREE_SHORT_CELLS = 0.5          # free space stops this far short of the return
CLEAR_RANGE_M = 2.5             # ... and this far from the laser
EDGE_EPS = 1e-6                 # rays stop this fraction short of the window's edge


class LocalGrid(object):
    """A log-odds occupancy grid in odom, a window of size_m square that follows the robot.

    Attributes: logodds ((n, n) float array indexed [ix, iy]), resolution_m, n (cells a side),
    origin_cell (the lattice index of window cell (0, 0): its corner is at
    origin_cell * resolution_m in odom)."""

    def __init__(self, size_m=SIZE_M, resolution_m=RESOLUTION_M,
                 recentre_margin_m=RECENTRE_MARGIN_M, centre_xy=(0.0, 0.0),
                 hit_logodds=HIT_LOGODDS, miss_logodds=MISS_LOGODDS, min_logodds=MIN_LOGODDS,
                 max_logodds=MAX_LOGODDS, occupied_logodds=OCCUPIED_LOGODDS,
                 free_logodds=FREE_LOGODDS, clear_range_m=CLEAR_RANGE_M):
        if not resolution_m > 0.0 or not size_m >= 2.0 * resolution_m:
            raise ValueError('need resolution_m > 0 and size_m >= 2 cells, got %r, %r'
                             % (resolution_m, size_m))
        if not min_logodds < free_logodds < occupied_logodds < max_logodds:
            raise ValueError('need min_logodds < free_logodds < occupied_logodds < max_logodds')
        self.resolution_m = float(resolution_m)
        self.n = int(round(size_m / resolution_m))
        self.recentre_margin_m = recentre_margin_m
        self.hit_logodds, self.miss_logodds = hit_logodds, miss_logodds
        self.min_logodds, self.max_logodds = min_logodds, max_logodds
        self.occupied_logodds, self.free_logodds = occupied_logodds, free_logodds
        self.clear_range_m = clear_range_m
        self.logodds = np.zeros((self.n, self.n))
        self.origin_cell = self._origin_for(centre_xy)
        self._distance = None

    # --- cells and odom ---------------------------------------------------------------
    def _origin_for(self, xy):
        centre = np.floor(np.asarray(xy[:2], dtype=float) / self.resolution_m).astype(int)
        return centre - self.n // 2

    def world_to_cell(self, xy, origin_cell=None):
        """Window cell indices (ix, iy) of odom points: (2,) for one point, (N, 2) for many.

        Integers; they may lie outside the window (see in_bounds). origin_cell: of the window
        as it was then (an earlier origin_cell), instead of now."""
        xy = np.asarray(xy, dtype=float)
        origin = self.origin_cell if origin_cell is None else origin_cell
        return np.floor(xy / self.resolution_m).astype(int) - origin

    def cell_to_world(self, cells):
        """The odom centre of window cells: (2,) for one cell, (N, 2) for many."""
        cells = np.asarray(cells, dtype=float)
        return (cells + self.origin_cell + 0.5) * self.resolution_m

    def in_bounds(self, cells):
        """True for each cell (or the one cell) inside the window."""
        cells = np.asarray(cells)
        return np.all((cells >= 0) & (cells < self.n), axis=-1)

    def contains(self, xy):
        """True when an odom point lies in the window."""
        return bool(self.in_bounds(self.world_to_cell(xy)))

    def centre_xy(self):
        """The odom point at the window's centre."""
        return (self.origin_cell + self.n / 2.0) * self.resolution_m

    # --- the moving window -----------------------------------------------------------
    def follow(self, robot_xy):
        """Move the window to centre on robot_xy if it is over recentre_margin_m off centre.

        Returns True when it moved (every cell index then changes)."""
        off = np.abs(np.asarray(robot_xy[:2], dtype=float) - self.centre_xy())
        if not np.all(np.isfinite(off)) or np.all(off <= self.recentre_margin_m):
            return False
        new_origin = self._origin_for(robot_xy)
        shift = new_origin - self.origin_cell
        moved = np.zeros_like(self.logodds)
        n = self.n
        if np.all(np.abs(shift) < n):
            src = [slice(max(s, 0), n + min(s, 0)) for s in shift]
            dst = [slice(max(-s, 0), n + min(-s, 0)) for s in shift]
            moved[dst[0], dst[1]] = self.logodds[src[0], src[1]]
        self.logodds = moved
        self.origin_cell = new_origin
        self._distance = None
        return True

    # --- the laser ---------------------------------------------------------------------
    def update(self, robot_pose_odom, laser_pose_base, ranges, angle_min_rad,
               angle_increment_rad, range_max_m=neato.SCAN_RANGE_MAX_M,
               range_min_m=neato.MIN_VISIBLE_RANGE_M):
        """Add one scan taken at robot_pose_odom (x, y, yaw), the laser at laser_pose_base.

        Moves the window first if the robot has left its centre. Returns the number of beams
        that held a return. A non-finite pose or angle is ignored (returns 0). range_min_m
        is never below neato.MIN_VISIBLE_RANGE_M (a LaserScan's range_min says 0.02 m)."""
        if robot_pose_odom is None or laser_pose_base is None or not (
                np.all(np.isfinite(robot_pose_odom)) and math.isfinite(angle_min_rad)
                and math.isfinite(angle_increment_rad)):
            return 0
        self.follow(robot_pose_odom)
        r = np.asarray(ranges, dtype=float).ravel()
        with np.errstate(invalid='ignore'):
            valid = np.isfinite(r) & (r >= max(range_min_m, neato.MIN_VISIBLE_RANGE_M)) \
                & (r <= range_max_m)
        lx, ly, lyaw = compose(robot_pose_odom, laser_pose_base)
        angles = lyaw + angle_min_rad + angle_increment_rad * np.flatnonzero(valid)
        r = r[valid]
        if r.size == 0:
            return 0
        # in cell units, from the window's corner
        res = self.resolution_m
        ox, oy = lx / res - self.origin_cell[0], ly / res - self.origin_cell[1]
        cos_a, sin_a = np.cos(angles), np.sin(angles)
        reach = r / res
        hit = self._mark(ox + reach * cos_a, oy + reach * sin_a)
        if 0.0 <= ox < self.n and 0.0 <= oy < self.n:
            free = self._trace(ox, oy, cos_a, sin_a, np.minimum(
                reach - FREE_SHORT_CELLS, self.clear_range_m / res))
        else:                                           # the laser is off the window
            free = np.zeros_like(hit)
        free &= ~hit
        self.logodds.ravel()[free] += self.miss_logodds
        self.logodds.ravel()[hit] += self.hit_logodds
        np.clip(self.logodds, self.min_logodds, self.max_logodds, out=self.logodds)
        self._distance = None
        return int(r.size)

    def _trace(self, ox, oy, cos_a, sin_a, length):
        """A flat bool mask of the cells on the rays from (ox, oy), each length long (cells).

        Each ray is cut where it leaves the window, then sampled every RAY_STEP_CELLS in one
        (beams, samples) array; a ray's samples past its end repeat its end (no masking)."""
        n = self.n
        inside = n * (1.0 - EDGE_EPS)
        with np.errstate(divide='ignore', invalid='ignore'):
            exit_x = np.where(cos_a > 0.0, (inside - ox) / cos_a,
                              np.where(cos_a < 0.0, -ox * (1.0 - EDGE_EPS) / cos_a, np.inf))
            exit_y = np.where(sin_a > 0.0, (inside - oy) / sin_a,
                              np.where(sin_a < 0.0, -oy * (1.0 - EDGE_EPS) / sin_a, np.inf))
        t_end = np.maximum(np.minimum(length, np.minimum(exit_x, exit_y)), 0.0)
        t_end = t_end.astype(np.float32)[:, np.newaxis]
        steps = int(math.ceil(float(t_end.max()) / RAY_STEP_CELLS)) + 1
        t = np.minimum(np.arange(steps, dtype=np.float32) * np.float32(RAY_STEP_CELLS), t_end)
        ix = (np.float32(ox) + t * cos_a.astype(np.float32)[:, np.newaxis]).astype(np.int32)
        iy = (np.float32(oy) + t * sin_a.astype(np.float32)[:, np.newaxis]).astype(np.int32)
        mask = np.zeros(n * n, dtype=bool)
        mask[ix * n + iy] = True
        return mask

    def _mark(self, fx, fy):
        """A flat (n * n,) bool mask of the window cells holding any of the points (cell units)."""
        n = self.n
        keep = (fx >= 0.0) & (fx < n) & (fy >= 0.0) & (fy < n)
        mask = np.zeros(n * n, dtype=bool)
        mask[fx[keep].astype(int) * n + fy[keep].astype(int)] = True
        return mask

    # --- what it says ------------------------------------------------------------------
    def occupied(self):
        return self.logodds > self.occupied_logodds

    def free(self):
        return self.logodds < self.free_logodds

    def unknown(self):
        return ~self.occupied() & ~self.free()

    def distance_to_occupied(self):
        """(n, n) metres from each cell's centre to the nearest occupied cell's; inf if none."""
        if self._distance is None:
            # a new array each time, never altered after: the planner hands it to the
            # control loop's thread (LocalPlanner.clearance_m)
            self._distance = distance_transform(self.occupied()) * self.resolution_m
        return self._distance

    def inflated(self, radius_m):
        """(n, n) bool: the cells within radius_m of an occupied cell (those included)."""
        return self.distance_to_occupied() <= radius_m


def grow(mask, cells):
    """A 2-D bool mask grown by `cells` cells: with scipy by that many 4-connected steps (a
    diamond), without it by the Euclidean distance (a disc)."""
    mask = np.asarray(mask, dtype=bool)
    if cells <= 0 or not mask.any():
        return mask.copy()
    if _ndimage is not None:
        return _ndimage.binary_dilation(mask, iterations=int(cells))
    return distance_transform(mask) <= cells


def distance_transform(occupied):
    """Distance, in cells, from each cell to the nearest True cell of a 2-D mask; inf if none."""
    occupied = np.asarray(occupied, dtype=bool)
    if not occupied.any():
        return np.full(occupied.shape, np.inf)
    if _ndimage is not None:
        return _ndimage.distance_transform_edt(~occupied)
    return distance_transform_numpy(occupied)


def distance_transform_numpy(occupied):
    """The exact Euclidean distance transform in numpy, in two passes (for want of scipy).

    Pass 1, along axis 0: g[i, j] = the distance to the nearest True cell in column j.
    Pass 2, along axis 1: d[i, j]^2 = min over k of g[i, k]^2 + (j - k)^2, as one vectorised
    minimum per k (n passes over the grid: a few ms for 160 x 160)."""
    occupied = np.asarray(occupied, dtype=bool)
    nx, ny = occupied.shape
    index = np.arange(nx, dtype=float)[:, np.newaxis] * np.ones((1, ny))
    before = np.where(occupied, index, -np.inf)
    np.maximum.accumulate(before, axis=0, out=before)
    after = np.where(occupied, index, np.inf)[::-1]
    after = np.minimum.accumulate(after, axis=0)[::-1]
    g2 = np.minimum(index - before, after - index) ** 2
    cols = np.arange(ny, dtype=float)
    best = np.full((nx, ny), np.inf)
    for k in range(ny):
        np.minimum(best, g2[:, k:k + 1] + (cols - k) ** 2, out=best)
    return np.sqrt(best)
