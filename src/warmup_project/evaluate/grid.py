"""Free space of a world on a grid: is a scene passable, and how long is its shortest path.

Pure numpy. A cell is free when a disc of the robot's radius (plus a margin) centred there
touches no wall segment and no round obstacle. Used by the scene generators to prove
each scene feasible, and by the evaluator to judge a path against the shortest free one.
"""
import heapq
import math

import numpy as np

from warmup_project.neato import ROBOT_RADIUS_M

CELL_M = 0.05
PAD_M = 0.5                 # the grid reaches this far past everything in the world
DIAGONAL = math.sqrt(2.0)
NEIGHBOURS = ((1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
              (1, 1, DIAGONAL), (1, -1, DIAGONAL), (-1, 1, DIAGONAL), (-1, -1, DIAGONAL))


class FreeGrid(object):
    """The cells where the robot's centre may be, for segments (M, 4) and obstacles (K, 3).

    bounds (x0, y0, x1, y1): the area covered (default: everything in the world, padded,
    and the points given in `include`).
    """

    def __init__(self, segments, obstacles, inflate_m=ROBOT_RADIUS_M, cell_m=CELL_M,
                 bounds=None, include=()):
        seg = np.asarray(segments, dtype=float).reshape(-1, 4)
        obs = np.asarray(obstacles, dtype=float).reshape(-1, 3)
        if bounds is None:
            xs = list(seg[:, 0]) + list(seg[:, 2]) + list(obs[:, 0]) + [p[0] for p in include]
            ys = list(seg[:, 1]) + list(seg[:, 3]) + list(obs[:, 1]) + [p[1] for p in include]
            bounds = (min(xs) - PAD_M, min(ys) - PAD_M, max(xs) + PAD_M, max(ys) + PAD_M)
        self.x0, self.y0 = bounds[0], bounds[1]
        self.cell_m = cell_m
        self.nx = int(math.ceil((bounds[2] - bounds[0]) / cell_m)) + 1
        self.ny = int(math.ceil((bounds[3] - bounds[1]) / cell_m)) + 1
        cx = self.x0 + cell_m * np.arange(self.nx)
        cy = self.y0 + cell_m * np.arange(self.ny)
        px, py = np.meshgrid(cx, cy, indexing='ij')
        gap = np.full(px.shape, np.inf)
        for x1, y1, x2, y2 in seg:
            ex, ey = x2 - x1, y2 - y1
            len2 = max(ex * ex + ey * ey, 1e-12)
            u = np.clip(((px - x1) * ex + (py - y1) * ey) / len2, 0.0, 1.0)
            gap = np.minimum(gap, np.hypot(x1 + u * ex - px, y1 + u * ey - py))
        for ox, oy, r in obs:
            gap = np.minimum(gap, np.hypot(px - ox, py - oy) - r)
        self.gap_m = gap                    # distance from each cell centre to the nearest surface
        self.free = gap > inflate_m

    def cell(self, xy):
        i = int(round((xy[0] - self.x0) / self.cell_m))
        j = int(round((xy[1] - self.y0) / self.cell_m))
        return i, j

    def inside(self, ij):
        return 0 <= ij[0] < self.nx and 0 <= ij[1] < self.ny

    def is_free(self, xy):
        ij = self.cell(xy)
        return self.inside(ij) and bool(self.free[ij])

    def shortest_path_m(self, start_xy, goal_xy):
        """The length of the shortest 8-connected free path (m), or None when there is none."""
        start, goal = self.cell(start_xy), self.cell(goal_xy)
        if not (self.inside(start) and self.inside(goal)) or not (self.free[start] and
                                                                  self.free[goal]):
            return None
        best = np.full(self.free.shape, np.inf)
        best[start] = 0.0
        queue = [(0.0, start)]
        while queue:
            d, (i, j) = heapq.heappop(queue)
            if (i, j) == goal:
                return d * self.cell_m
            if d > best[i, j]:
                continue
            for di, dj, step in NEIGHBOURS:
                n = (i + di, j + dj)
                if not self.inside(n) or not self.free[n]:
                    continue
                # no cutting a blocked corner diagonally
                if di and dj and not (self.free[i + di, j] and self.free[i, j + dj]):
                    continue
                nd = d + step
                if nd < best[n]:
                    best[n] = nd
                    heapq.heappush(queue, (nd, n))
        return None

    def widest_clearance_m(self, start_xy, goal_xy):
        """The clearance of the widest way from start to goal: the largest c for which an
        8-connected path of cells joins them on which the body (ROBOT_RADIUS_M) keeps c from
        every surface (a maximin search on gap_m; a diagonal step counts its two side cells
        too). From cell centres only, so within about half a cell's diagonal of the true
        value, either way; at most the grid's PAD_M past the world's things. None when start or
        goal is off the grid; may be negative."""
        start, goal = self.cell(start_xy), self.cell(goal_xy)
        if not (self.inside(start) and self.inside(goal)):
            return None
        gap = self.gap_m
        best = np.full(gap.shape, -np.inf)
        best[start] = gap[start]
        queue = [(-gap[start], start)]
        while queue:
            b, (i, j) = heapq.heappop(queue)
            b = -b
            if (i, j) == goal:
                return float(b) - ROBOT_RADIUS_M
            if b < best[i, j]:
                continue
            for di, dj, _ in NEIGHBOURS:
                n = (i + di, j + dj)
                if not self.inside(n):
                    continue
                nb = min(b, gap[n])
                if di and dj:
                    nb = min(nb, gap[i + di, j], gap[i, j + dj])
                if nb > best[n]:
                    best[n] = nb
                    heapq.heappush(queue, (-nb, n))
        return None

    def reachable(self, start_xy, goal_xy):
        return self.shortest_path_m(start_xy, goal_xy) is not None
