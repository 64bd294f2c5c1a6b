"""LocalPlanner: the local grid, a plan over it once a scan, and the path kept; for obstacle_avoid.

Pure numpy, no rospy. Poses are (x, y, yaw) in odom, paths (N, 2) odom points; metres, seconds.

    local = LocalPlanner(margin_m=0.02, safe_margin_m=0.07)
    local.add_scan(scan_pose_odom, laser_pose_base, ranges, angle_min_rad, angle_increment_rad,
                   range_max_m, range_min_m)       # every scan: perception.occupancy.LocalGrid
    path_xy = local.replan(now_s, robot_pose, goal_xy)          # at most once a scan
    local.no_path_s(now_s)          # how long every plan has failed (0.0 after a success)

One plan (`replan`), over control.planner's cost grid (beside obstacles steps cost more; the
body, inflated by a margin, never enters an occupied cell's inflation):
  margin safe_margin_m (default 0.07 m) when a way that wide exists, else halfway between the
         two, else margin_m (0.02 m): the tight margin alone put paths round a corner or a
         table leg with little more than it to spare, and the evaluator fails a run that comes
         within 0.05 m of anything; the safe one alone would shut the narrowest ways its scenes
         have (0.43 m, blurred by the grid's cells). A margin with no way costs a components
         check (with scipy), so there is still about one A* search a plan;
  start  the robot's cell; when the grid puts it in a lethal cell (an obstacle's cell within
         the body radius: the laser's noise, or a contact the bump reflex is backing out of), the
         nearest cell that is not, within START_SNAP_M (else the plan fails);
  goal   the goal's cell when the goal is in the window, the path's last point then the goal
         itself; when it is outside (the window is 8 m square round the robot), the window point
         nearest to it, or rather the border cell nearest that point that a way from the start
         reaches (the border may be a wall: a wall's cell is no goal). Such a sub-goal says
         little of whether the goal can be reached: its plans fail only when no way from the
         start reaches the border (the robot shut in); the goal itself is judged once it is in
         the window;
  search control.planner.plan, first in the box round robot and goal grown by BOX_PAD_M
         (1 m), then, if that box holds no way, over the whole window; over a cost grid in
         which every cell more than CORRIDOR_M (0.25 m) from the path being driven costs the
         keeper's switch factor more, so that a plan keeps to the way being driven, even past a
         spot just seen blocked, unless another way is clearly cheaper;
  keep   control.planner.PathKeeper: a new plan replaces the current path only when that one is
         blocked, left behind, leads elsewhere or costs clearly more; a failed plan keeps a current
         path that is still free. A current path that the plan's margin blocks but the tight one
         lets through gives way only to a plan at most the keeper's detour_factor (1.5) times
         as dear: a gap planned through at the safe margin reads a few millimetres narrower as
         the robot comes near, and dropping the path there for the way round turned the robot
         round in the gap, and often back (the obstacles world, seeds 3, 15 and 28 in lockstep,
         1 run of 4 in ROS: 7 m of path, 0.3 m short at 60 s). A kept path that ends on the
         border within the keeper's same_goal_m of a goal now in the window goes on to the
         goal, once a plan has found the goal reachable (PathKeeper.extend_to).
A failed plan (None from control.planner.plan: the goal enclosed, or in an obstacle's inflation)
starts, or extends, a run of failures; `no_path_s` is its length in time, from the first failed
plan to now, and a successful plan ends it. The caller gives up after some seconds of it: one
noisy scan must not end a run.
"""
import math

import numpy as np

from warmup_project import neato
from warmup_project.control import planner
from warmup_project.perception.occupancy import LocalGrid, grow

MARGIN_M = 0.02             # the body plus at least this keeps off what the grid holds. Small:
                            # the evaluator's scenes are passable for the body plus 0.05 m, and the
                            # grid's 0.05 m cells blur a gap's width by up to a cell
SAFE_MARGIN_M = 0.07        # ... and this where a way so wide exists: the evaluator's 0.05 m
                            # of clearance, with the grid's blur and the tracking error to spare
START_SNAP_M = 0.15         # a start in a lethal cell moves to a free cell at most this far
BOX_PAD_M = 1.0             # A* searches the box round robot and goal grown by this first
CORRIDOR_M = 0.25           # cells this near the current path are the way being driven


class GiveUpWatch(object):
    """update(now_s, goal_distance_m) -> True once the robot has not come progress_m nearer the
    goal than ever before for timeout_s (0: never). A robot that swings between two ways in
    comes no nearer than on its first try; one that follows a long detour gets nearer in the end.
    """

    def __init__(self, timeout_s, progress_m):
        self.timeout_s, self.progress_m = timeout_s, progress_m
        self.reset()

    def reset(self):
        self.best_m = self.since_s = None

    def update(self, now_s, goal_distance_m):
        if self.since_s is None or now_s < self.since_s or \
                goal_distance_m < self.best_m - self.progress_m:
            self.best_m, self.since_s = goal_distance_m, now_s      # a new best (or a restart)
        return self.timeout_s > 0.0 and now_s - self.since_s >= self.timeout_s


class LocalPlanner(object):
    """The grid, the planner and the kept path (see the module docstring).

    After each replan: path_xy (the path to drive, or None), planned (True when this plan
    found a way), target_xy (the point planned to: the goal or its sub-goal in the window),
    clipped (True when that is a sub-goal)."""

    def __init__(self, margin_m=MARGIN_M, safe_margin_m=SAFE_MARGIN_M,
                 clearance_weight=planner.CLEARANCE_WEIGHT, prefer_m=planner.PREFER_M,
                 start_snap_m=START_SNAP_M, box_pad_m=BOX_PAD_M, grid_kwargs=None, keeper=None):
        self.margin_m = margin_m
        self.safe_margin_m = max(safe_margin_m, margin_m)
        self.clearance_weight, self.prefer_m = clearance_weight, prefer_m
        self.start_snap_m = start_snap_m
        self.box_pad_m = box_pad_m
        self.grid_kwargs = dict(grid_kwargs or {})      # LocalGrid's (size_m, resolution_m...)
        self.keeper = keeper if keeper is not None else planner.PathKeeper()
        self.reset()

    def reset(self):
        """Forget the grid, the path and the failures."""
        self.grid = LocalGrid(**self.grid_kwargs)
        self.keeper.reset()
        self.path_xy = None
        self.planned = False
        self.target_xy = None
        self.clipped = False
        self.failed_since_s = None
        self.margin_used_m = None
        self.plans = 0
        self.failures = 0
        self._seen = None               # (distance field, origin cell) of the last plan

    @property
    def inflate_m(self):
        """The tight inflation: no path comes nearer than this to an occupied cell."""
        return neato.ROBOT_RADIUS_M + self.margin_m

    def add_scan(self, scan_pose_odom, laser_pose_base, ranges, angle_min_rad,
                 angle_increment_rad, range_max_m=neato.SCAN_RANGE_MAX_M,
                 range_min_m=neato.MIN_VISIBLE_RANGE_M):
        """One scan into the grid, seen from scan_pose_odom (the pose at its stamp)."""
        return self.grid.update(scan_pose_odom, laser_pose_base, ranges, angle_min_rad,
                                angle_increment_rad, range_max_m, range_min_m)

    def replan(self, now_s, robot_pose, goal_xy):
        """Plan from robot_pose to goal_xy over the grid now; returns the path to drive.

        With the safe margin first, then, only if that finds no way, one halfway to the tight
        one, then the tight one (with scipy a goal cut off is told by a components check, so a
        margin with no way costs no search)."""
        grid = self.grid
        grid.follow(robot_pose)
        distance_m = grid.distance_to_occupied()
        # the clearance the control loop reads, with the path below: the grid's own arrays,
        # for LocalGrid replaces its distance field (and origin) on a change, never alters them
        seen = (distance_m, grid.origin_cell.copy())
        goal_xy = np.asarray(goal_xy[:2], dtype=float)
        self.clipped = not grid.contains(goal_xy)
        margins = (self.safe_margin_m, 0.5 * (self.safe_margin_m + self.margin_m),
                   self.margin_m) if self.safe_margin_m > self.margin_m else (self.margin_m,)
        for i, margin_m in enumerate(margins):
            cost = self._cost(distance_m, margin_m)
            cells = self._plan(self._keep_to_the_way(cost), robot_pose, goal_xy)
            if cells is not None:
                break
        self.margin_used_m = margin_m if cells is not None else None
        # the path being driven is a tight way if only the tightest margin lets it through
        tight_cost = self._cost(distance_m, margins[-1]) if i + 1 < len(margins) else None
        self.plans += 1
        candidate = None
        if cells is not None:
            candidate = grid.cell_to_world(np.asarray(cells)).reshape(-1, 2)
            if not self.clipped:
                candidate[-1] = goal_xy         # the goal itself, not its cell's centre
            self.target_xy = candidate[-1].copy()
            self.failed_since_s = None
        else:
            self.failures += 1
            if self.failed_since_s is None or now_s < self.failed_since_s:
                self.failed_since_s = now_s
        self.planned = cells is not None
        # the keeper judges the current path by the margin that found this plan: a tight path is
        # dropped as blocked once a safe one exists, and kept while only a tight one does
        path = self.keeper.choose(candidate, cost, grid.world_to_cell, robot_pose, tight_cost)
        if self.planned and not self.clipped:
            # a path kept from when the goal was outside the window ends on a border cell a
            # few centimetres from it (the keeper keeps it when the ends are within its
            # same_goal_m): it goes on to the goal, else the pursuit stopped short and the
            # give-up watch called the goal unreachable. Only after a plan that found the goal
            # reachable, and only that near: else the last step could cross a wall
            path = self.keeper.extend_to(goal_xy)
        self.path_xy, self._seen = path, seen      # together, for the control loop's thread
        return self.path_xy

    def _cost(self, distance_m, margin_m):
        return planner.cost_grid(distance_m, neato.ROBOT_RADIUS_M + margin_m,
                                 clearance_weight=self.clearance_weight, prefer_m=self.prefer_m)

    def _keep_to_the_way(self, cost):
        """The cost grid with every passable cell more than CORRIDOR_M from the current path
        dearer by the keeper's switch factor, so that a plan keeps to the way being driven
        unless another is clearly cheaper: also the plan that replaces a path just blocked, which
        else took the cheapest way of all, often one the grid had not yet seen shut, and the
        robot swung between two ways round a block until it gave up."""
        path = self.keeper.path_xy
        if path is None or len(path) < 2:
            return cost
        cells = np.asarray(self.grid.world_to_cell(path)).reshape(-1, 2)
        cells = cells[self.grid.in_bounds(cells)]
        if not len(cells):
            return cost
        near = np.zeros(cost.shape, dtype=bool)
        near[cells[:, 0], cells[:, 1]] = True
        near = grow(near, int(math.ceil(CORRIDOR_M / self.grid.resolution_m)))
        out = np.array(cost, dtype=float)
        far = ~near & (out < planner.INFLATED_COST)
        out[far] *= 1.0 / (1.0 - self.keeper.switch_factor)
        return out

    def _plan(self, cost, robot_pose, goal_xy):
        start = self._start_cell(cost, self.grid.world_to_cell(robot_pose[:2]))
        if start is None:
            return None
        goal = self._goal_cell(cost, start, goal_xy)
        if goal is None:
            return None
        pad = None if self.box_pad_m is None else int(math.ceil(self.box_pad_m /
                                                                self.grid.resolution_m))
        return planner.plan(cost, start, goal, pad)

    def clearance_m(self, robot_xy):
        """Metres from the body's edge at robot_xy to the nearest occupied cell of the grid as
        the last plan saw it (inf before a plan, off the window or with nothing occupied; may
        be negative). From that plan's own arrays, never the grid's: the controller asks
        from its control loop while the next scan may be going into the grid on another
        thread."""
        if self._seen is None:
            return math.inf
        distance_m, origin_cell = self._seen
        cell = self.grid.world_to_cell(robot_xy[:2], origin_cell)
        if not self.grid.in_bounds(cell):
            return math.inf
        return float(distance_m[cell[0], cell[1]]) - neato.ROBOT_RADIUS_M

    def no_path_s(self, now_s):
        """Seconds since the first of the plans that have all failed since; 0.0 after a success."""
        if self.failed_since_s is None:
            return 0.0
        return max(0.0, now_s - self.failed_since_s)

    def _start_cell(self, cost, cell):
        """The robot's cell, or the nearest non-lethal one within start_snap_m; None if none."""
        cell = np.asarray(cell, dtype=int)
        if not self.grid.in_bounds(cell):
            return None
        if np.isfinite(cost[cell[0], cell[1]]):
            return tuple(int(c) for c in cell)
        r = int(math.ceil(self.start_snap_m / self.grid.resolution_m))
        lo = np.maximum(cell - r, 0)
        hi = np.minimum(cell + r + 1, cost.shape)
        patch = np.isfinite(cost[lo[0]:hi[0], lo[1]:hi[1]])
        if not patch.any():
            return None
        ix, iy = np.nonzero(patch)
        d2 = (ix + lo[0] - cell[0]) ** 2 + (iy + lo[1] - cell[1]) ** 2
        k = int(np.argmin(d2))
        if d2[k] > r * r:
            return None
        return int(ix[k] + lo[0]), int(iy[k] + lo[1])

    def _goal_cell(self, cost, start, goal_xy):
        """The goal's cell in the window; outside it, the reachable border cell nearest it.

        None when no border cell is reachable: then nothing outside the window is."""
        grid = self.grid
        cell = grid.world_to_cell(goal_xy)
        if not self.clipped:
            return tuple(int(c) for c in cell)
        target = np.clip(cell, 0, grid.n - 1)
        region = planner.reachable(cost, start) & planner.passable(cost)
        region[1:-1, 1:-1] = False                      # the border only
        if not region.any():
            return None
        ix, iy = np.nonzero(region)
        k = int(np.argmin((ix - target[0]) ** 2 + (iy - target[1]) ** 2))
        return int(ix[k]), int(iy[k])
