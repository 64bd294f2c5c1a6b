"""A* over the local grid, preferring clearance; and a keeper that does not flip-flop between paths.

Pure Python (heapq) and numpy, no rospy. Cells are (ix, iy) window indices of a
perception.occupancy.LocalGrid, arrays are indexed [ix, iy]; paths kept across updates are (N, 2)
odom points, because a window's cell indices change when it moves.

    cost = cost_grid(grid.distance_to_occupied(), inflate_m=neato.ROBOT_RADIUS_M + margin_m)
    cells = plan(cost, tuple(grid.world_to_cell(robot_xy)), tuple(grid.world_to_cell(goal_xy)))
    path_xy = keeper.choose(None if cells is None else grid.cell_to_world(cells),
                            cost, grid.world_to_cell, robot_xy)

The cost grid (`cost_grid`): a multiplier of each step's length into a cell, from d, the cell's
distance to the nearest occupied cell (the distance transform):
  d <= lethal_m (default neato.ROBOT_RADIUS_M): inf, never entered (the body would touch);
  d <= inflate_m: INFLATED_COST, impassable, except on the way out when the robot stands in it
    (the field lets it come nearer than the margin): a path may start through such cells, the
    fewest it can, but can never go back into them;
  else 1 + clearance_weight * max(0, (prefer_m - d) / prefer_m) (defaults 3.0 and 0.6 m): a
    step beside an obstacle costs up to four times one in the open, so of two ways round it the
    wider wins unless it is much longer (in test_planner a 0.45 m gap on the straight line loses
    to a 1.2 m one beside it).
Unknown cells have d from the occupied cells alone: the planner is optimistic about them.

`plan`: A* 8-connected, step lengths 1 and sqrt(2) cells, no diagonal step past a blocked
corner, the octile distance as the heuristic (admissible: every multiplier is >= 1). It returns
the cells from start to goal, or None when there is no way (the goal off the window, in an
inflated cell, or enclosed; the start in a lethal cell). With scipy, a connected-components
check answers an enclosed goal in a millisecond; without it the search exhausts all it can
reach. Given pad_cells (LocalPlanner gives 1 m), it searches first in the box round start and
goal grown by that many cells, and over the whole grid only when that box holds no way: most
ways keep near the line between them, and the search and its set-up cost in proportion to the
cells searched (in the evaluator's obstacle scenes a plan's median went from 8.6 to 3.0 ms).
A way that leaves the box exists only through the whole grid's search, so a cheaper way round
outside the box loses to one inside it; the box must be wide enough for the detours that
matter. The loop in Python only adds and compares: the grid has a border of inf, so it needs
no bounds checks.

`PathKeeper.choose`: the path to drive. A new plan replaces the current path only when the
current one is blocked (a point past its start is impassable now), the robot has strayed more
than rejoin_m (default 0.3 m) from it, the goal has moved (ends over same_goal_m, 0.1 m, apart),
or the new one is cheaper by switch_factor (default 25 %). Otherwise the robot would swap ways
round an obstacle whenever the noise in a scan made the other one a little cheaper. A current
path blocked only by the plan's margin, not by the tightest (given as tight_cost), is kept
unless the new one costs at most detour_factor (1.5) times as much.
"""
import heapq
import math

import numpy as np

from warmup_project import neato

try:
    from scipy import ndimage as _ndimage
except ImportError:
    _ndimage = None

INFLATED_COST = 1000.0          # the inflated ring: impassable, except to leave it
CLEARANCE_WEIGHT = 3.0
PREFER_M = 0.6
SWITCH_FACTOR = 0.25
DETOUR_FACTOR = 1.5             # a tight way being driven gives way to a wider one this dear
REJOIN_M = 0.3
SAME_GOAL_M = 0.1
SQRT2 = math.sqrt(2.0)
_EIGHT = np.ones((3, 3), dtype=bool)    # 8-connectivity for the components check


def cost_grid(distance_m, inflate_m, lethal_m=neato.ROBOT_RADIUS_M,
              clearance_weight=CLEARANCE_WEIGHT, prefer_m=PREFER_M):
    """Step-cost multipliers from a distance transform in metres (see the module docstring)."""
    d = np.asarray(distance_m, dtype=float)
    if prefer_m > 0.0 and clearance_weight > 0.0:
        cost = 1.0 + clearance_weight * np.clip((prefer_m - d) / prefer_m, 0.0, 1.0)
    else:
        cost = np.ones(d.shape)
    cost[d <= inflate_m] = INFLATED_COST
    cost[(d <= min(lethal_m, inflate_m)) | np.isnan(d)] = np.inf
    return cost


def passable(cost):
    """Bool array: the cells a path may cross (outside the inflated ring and the lethal core)."""
    return np.asarray(cost, dtype=float) < INFLATED_COST


def plan(cost, start_cell, goal_cell, pad_cells=None):
    """A* from start_cell to goal_cell over cost: a list of (ix, iy), start first, or None.

    None: start or goal off the grid, the goal not passable (in an obstacle or its inflation),
    the start lethal (the body touches an obstacle), or no way between them. With pad_cells,
    the search runs first in the box round start and goal grown by that many cells, and over
    the whole grid only when the box holds no way (see the module docstring)."""
    cost = np.asarray(cost, dtype=float)
    nx, ny = cost.shape
    (sx, sy), (gx, gy) = (int(c) for c in start_cell), (int(c) for c in goal_cell)
    if not (0 <= sx < nx and 0 <= sy < ny and 0 <= gx < nx and 0 <= gy < ny):
        return None
    if (sx, sy) == (gx, gy):
        return [(sx, sy)]
    if not cost[gx, gy] < INFLATED_COST or not np.isfinite(cost[sx, sy]):
        return None
    if pad_cells is not None:
        lo = (max(min(sx, gx) - pad_cells, 0), max(min(sy, gy) - pad_cells, 0))
        hi = (min(max(sx, gx) + pad_cells + 1, nx), min(max(sy, gy) + pad_cells + 1, ny))
        if (hi[0] - lo[0]) * (hi[1] - lo[1]) < nx * ny:
            box = cost[lo[0]:hi[0], lo[1]:hi[1]]
            start, goal = (sx - lo[0], sy - lo[1]), (gx - lo[0], gy - lo[1])
            if _ndimage is None or _connected(box, start, goal):
                cells = _search(box, start, goal)
                if cells is not None:
                    return [(x + lo[0], y + lo[1]) for x, y in cells]
    if _ndimage is not None and not _connected(cost, (sx, sy), (gx, gy)):
        return None
    return _search(cost, (sx, sy), (gx, gy))


def _search(cost, start_cell, goal_cell):
    """The A* search itself (plan's checks done): the cells from start to goal, or None.

    Over the grid with a border of inf, flattened, so that it needs no bounds checks. The move
    rules are tested as the search meets each cell: out of a passable cell, into a passable
    cell, and on a diagonal past two passable cells; out of an inflated (ring) cell, on the way
    out of it, into and past any cell that is not lethal."""
    nx, ny = cost.shape
    width = ny + 2
    padded = np.full((nx + 2, width), np.inf)
    padded[1:-1, 1:-1] = cost
    c = padded.ravel().tolist()
    (sx, sy), (gx, gy) = start_cell, goal_cell
    start, goal = (sx + 1) * width + sy + 1, (gx + 1) * width + gy + 1
    h = _octile(nx + 2, width, gx + 1, gy + 1)
    # (offset, step length, the two cells a diagonal passes: offsets, 0 for a straight move)
    moves = [(1, 1.0, 0, 0), (-1, 1.0, 0, 0), (width, 1.0, 0, 0), (-width, 1.0, 0, 0)]
    moves += [(dx * width + dy, SQRT2, dx * width, dy) for dx in (-1, 1) for dy in (-1, 1)]
    g = [math.inf] * len(c)
    g[start] = 0.0
    parent = {start: None}
    heap = [(h[start], start)]
    pop, push, inf = heapq.heappop, heapq.heappush, math.inf
    while heap:
        f, here = pop(heap)
        if here == goal:
            break
        g_here = g[here]
        if f > g_here + h[here]:                # a stale entry: here was reached cheaper since
            continue
        limit = INFLATED_COST if c[here] < INFLATED_COST else inf   # passable, or the ring
        for offset, length, side_a, side_b in moves:
            there = here + offset
            c_there = c[there]
            if c_there >= limit or (side_a and (c[here + side_a] >= limit or
                                                c[here + side_b] >= limit)):
                continue
            g_there = g_here + length * c_there
            if g_there < g[there]:
                g[there] = g_there
                parent[there] = here
                push(heap, (g_there + h[there], there))
    if goal not in parent:
        return None
    path, node = [], goal
    while node is not None:
        path.append((node // width - 1, node % width - 1))
        node = parent[node]
    return path[::-1]


def _connected(cost, start, goal):
    """False when no 8-connected way joins start to goal (a quick no, before the search)."""
    return bool(reachable(cost, start)[goal])


def reachable(cost, start_cell):
    """(nx, ny) bool: the cells an 8-connected way from start_cell can reach.

    Over the passable cells and, when the start is in the ring, the ring cells joined to it
    (the way out). Without scipy: every passable cell (an optimistic answer)."""
    cost = np.asarray(cost, dtype=float)
    start = tuple(int(c) for c in start_cell)
    region = passable(cost)
    if not (0 <= start[0] < cost.shape[0] and 0 <= start[1] < cost.shape[1]):
        return np.zeros(cost.shape, dtype=bool)
    if _ndimage is None:
        return region
    if not region[start]:
        if not np.isfinite(cost[start]):
            return np.zeros(cost.shape, dtype=bool)
        ring, _ = _ndimage.label(np.isfinite(cost) & ~region, structure=_EIGHT)
        region |= ring == ring[start]
    labels, _ = _ndimage.label(region, structure=_EIGHT)
    return labels == labels[start]


def _octile(nx, ny, gx, gy):
    """The octile distance of every cell of an nx x ny grid to (gx, gy), as a flat list."""
    dx = np.abs(np.arange(nx) - gx)[:, np.newaxis] * np.ones((1, ny))
    dy = np.abs(np.arange(ny) - gy)[np.newaxis, :] * np.ones((nx, 1))
    return (dx + dy + (SQRT2 - 2.0) * np.minimum(dx, dy)).ravel().tolist()


def path_cost(cost, to_cell, path_xy):
    """The cost of an odom path over a cost grid: each step's metres times its end cell's cost.

    to_cell maps (N, 2) odom points to (N, 2) cells (LocalGrid.world_to_cell). Points off the
    window cost 1 (unknown, optimistic); inf cells cost INFLATED_COST (the sum stays finite)."""
    xy = np.asarray(path_xy, dtype=float).reshape(-1, 2)
    if len(xy) < 2:
        return 0.0
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T) * _cell_costs(cost, to_cell, xy)[1:]))


def _cell_costs(cost, to_cell, xy):
    cost = np.asarray(cost, dtype=float)
    cells = np.asarray(to_cell(xy)).reshape(-1, 2)
    inside = np.all((cells >= 0) & (cells < cost.shape), axis=1)
    out = np.ones(len(cells))
    out[inside] = np.minimum(cost[cells[inside, 0], cells[inside, 1]], INFLATED_COST)
    return out


def blocked(cost, to_cell, path_xy):
    """True when a point of an odom path, past its first run of inflated cells, is impassable.

    That first run is the way out when the robot stands in the ring; a path is not blocked
    by where the robot already is."""
    costs = _cell_costs(cost, to_cell, path_xy)
    bad = costs >= INFLATED_COST
    if not bad.any():
        return False
    if bad.all():
        return True
    return bool(bad[int(np.argmin(bad)):].any())    # from the first passable point on


class PathKeeper(object):
    """choose(candidate_xy, cost, to_cell, robot_xy) -> the (N, 2) odom path to drive, or None.

    The current path is kept from its point nearest the robot on; see the module docstring for
    when a candidate (the new plan, or None when there is none) replaces it."""

    def __init__(self, switch_factor=SWITCH_FACTOR, rejoin_m=REJOIN_M, same_goal_m=SAME_GOAL_M,
                 detour_factor=DETOUR_FACTOR):
        self.switch_factor = switch_factor
        self.detour_factor = detour_factor
        self.rejoin_m = rejoin_m
        self.same_goal_m = same_goal_m
        self.path_xy = None

    def reset(self):
        self.path_xy = None

    def choose(self, candidate_xy, cost, to_cell, robot_xy, tight_cost=None):
        """tight_cost: the cost grid of the tightest margin (LocalPlanner's), when the plan's
        was wider: a current path blocked by the plan's margin but free by that one is a tight
        way; it gives way to the candidate only if that costs at most detour_factor times as
        much, else the robot stays on it rather than turn round for a long way round."""
        robot = np.asarray(robot_xy[:2], dtype=float)
        new = None if candidate_xy is None else np.asarray(candidate_xy, float).reshape(-1, 2)
        if self.path_xy is not None:
            gaps = np.hypot(*(self.path_xy - robot).T)
            nearest = int(np.argmin(gaps))
            self.path_xy = self.path_xy[nearest:]
            if gaps[nearest] > self.rejoin_m or blocked(cost, to_cell, self.path_xy) and (
                    tight_cost is None or blocked(tight_cost, to_cell, self.path_xy) or
                    new is None or path_cost(cost, to_cell, new) <= self.detour_factor * (
                        gaps[nearest] + path_cost(tight_cost, to_cell, self.path_xy))):
                self.path_xy = None
            elif new is not None and not blocked(cost, to_cell, self.path_xy):
                moved = np.hypot(*(new[-1] - self.path_xy[-1])) > self.same_goal_m
                old_cost = gaps[nearest] + path_cost(cost, to_cell, self.path_xy)
                if moved or path_cost(cost, to_cell, new) < (1.0 - self.switch_factor) * old_cost:
                    self.path_xy = None
        if self.path_xy is None:
            self.path_xy = new
        return self.path_xy

    def extend_to(self, goal_xy):
        """The current path, its end moved on to goal_xy when that is within same_goal_m of
        it (a step of at most two cells, between two cells a plan found passable)."""
        path, goal = self.path_xy, np.asarray(goal_xy[:2], dtype=float)
        if path is not None and len(path) and \
                1e-9 < float(np.hypot(*(path[-1] - goal))) <= self.same_goal_m:
            self.path_xy = np.vstack((path, goal[None, :]))
        return self.path_xy
