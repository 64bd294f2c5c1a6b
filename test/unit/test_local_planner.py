"""LocalPlanner (control/local_planner.py): the goal, its sub-goal outside the window, the start
in a lethal cell, and the run of failed plans that tells an unreachable goal."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control import planner
from warmup_project.control.local_planner import LocalPlanner

ROBOT = (0.0, 0.0, 0.0)


def occupy(local, xys):
    """Mark odom points occupied in the planner's grid (as a scan's returns would)."""
    grid = local.grid
    cells = grid.world_to_cell(np.asarray(xys, dtype=float).reshape(-1, 2))
    keep = grid.in_bounds(cells)
    grid.logodds[cells[keep, 0], cells[keep, 1]] = grid.max_logodds
    grid._distance = None           # the grid's cache, as update() clears it


def ring(centre, radius_m, step_m=0.02):
    a = np.arange(0.0, 2.0 * math.pi, step_m / radius_m)
    return np.column_stack((centre[0] + radius_m * np.cos(a), centre[1] + radius_m * np.sin(a)))


def test_a_goal_in_the_window_is_planned_to_and_the_path_ends_on_it():
    local = LocalPlanner()
    occupy(local, [(1.0, y) for y in np.arange(-0.4, 0.41, 0.02)])     # a short wall ahead
    path = local.replan(0.0, ROBOT, (2.03, 0.01))
    assert local.planned and not local.clipped
    assert path[-1] == pytest.approx((2.03, 0.01))
    assert local.no_path_s(5.0) == 0.0
    cost = planner.cost_grid(local.grid.distance_to_occupied(), local.inflate_m)
    assert not planner.blocked(cost, local.grid.world_to_cell, path)       # round the wall


def test_an_enclosed_goal_fails_and_the_failures_are_timed_until_a_plan_succeeds():
    local = LocalPlanner()
    occupy(local, ring((2.0, 0.0), 0.6))
    for t in (1.0, 1.2, 1.4):
        assert local.replan(t, ROBOT, (2.0, 0.0)) is None
        assert not local.planned
    assert local.no_path_s(4.0) == pytest.approx(3.0)       # from the first failure
    local.replan(4.2, ROBOT, (0.0, 2.0))                    # a goal outside the ring
    assert local.planned and local.no_path_s(4.5) == 0.0


def test_a_goal_outside_the_window_is_planned_to_the_nearest_window_border_cell():
    local = LocalPlanner()
    path = local.replan(0.0, ROBOT, (10.0, 1.0))
    grid = local.grid
    assert local.planned and local.clipped
    end = grid.world_to_cell(path[-1])
    assert end[0] == grid.n - 1                             # on the border toward the goal
    assert end[1] == grid.world_to_cell((0.0, 1.0))[1]      # its point nearest the goal
    assert local.no_path_s(1.0) == 0.0


def test_a_wall_on_the_border_moves_the_sub_goal_to_a_reachable_border_cell():
    local = LocalPlanner()
    grid = local.grid
    edge_x = float(grid.cell_to_world((grid.n - 1, 0))[0])
    occupy(local, [(edge_x, y) for y in np.arange(-2.0, 2.0, 0.02)])   # the border itself
    path = local.replan(0.0, ROBOT, (10.0, 0.0))
    assert local.planned
    end = grid.world_to_cell(path[-1])
    cost = planner.cost_grid(grid.distance_to_occupied(), local.inflate_m)
    assert cost[tuple(end)] < planner.INFLATED_COST
    assert end[0] == grid.n - 1                             # still the border toward the goal,
    assert abs(path[-1][1]) >= 2.0 + local.inflate_m - grid.resolution_m   # past the wall's end


def test_a_robot_shut_in_cannot_reach_a_goal_outside_the_window():
    local = LocalPlanner()
    occupy(local, ring((0.0, 0.0), 0.7))
    assert local.replan(0.0, ROBOT, (10.0, 0.0)) is None
    assert not local.planned


def test_a_start_in_a_lethal_cell_moves_to_the_nearest_free_one():
    local = LocalPlanner()
    occupy(local, [(0.12, y) for y in np.arange(-0.3, 0.31, 0.02)])     # inside the body
    cost = planner.cost_grid(local.grid.distance_to_occupied(), local.inflate_m)
    assert not np.isfinite(cost[tuple(local.grid.world_to_cell((0.0, 0.0)))])
    path = local.replan(0.0, ROBOT, (-2.0, 0.0))
    assert local.planned and path[-1] == pytest.approx((-2.0, 0.0))
    assert np.hypot(*(path[0] - np.zeros(2))) <= local.start_snap_m + local.grid.resolution_m


def test_the_grid_takes_a_scan_through_the_laser_pose():
    local = LocalPlanner()
    ranges = [2.0] * neato.SCAN_BEAMS
    local.add_scan(ROBOT, neato.LASER_POSE, ranges, neato.SCAN_ANGLE_MIN_RAD,
                   neato.SCAN_INCREMENT_RAD)
    assert local.grid.occupied().sum() > 100                # a ring of returns 2 m round
    local.reset()
    assert not local.grid.occupied().any() and local.path_xy is None


def wall_with_gap(local, x_m, gap_lo_m, gap_hi_m):
    """A wall across the whole window at x_m, open between gap_lo_m and gap_hi_m in y."""
    ys = np.arange(-4.5, 4.5, 0.02)
    occupy(local, [(x_m, y) for y in ys if not gap_lo_m < y < gap_hi_m])


def test_the_safe_margin_is_kept_where_a_way_is_wide_enough_for_it():
    local = LocalPlanner(margin_m=0.02, safe_margin_m=0.07)
    wall_with_gap(local, 1.0, -0.4, 0.4)            # 0.8 m: room for the safe margin
    path = local.replan(0.0, ROBOT, (2.0, 0.0))
    assert local.planned and local.margin_used_m == pytest.approx(0.07)
    assert np.min(local.grid.distance_to_occupied()[tuple(
        local.grid.world_to_cell(path[1:-1]).T)]) > neato.ROBOT_RADIUS_M + 0.07


def test_a_gap_too_narrow_for_the_safe_margin_is_taken_with_the_tight_one():
    local = LocalPlanner(margin_m=0.02, safe_margin_m=0.07)
    wall_with_gap(local, 1.0, -0.22, 0.22)          # 0.44 m between the cells' edges
    path = local.replan(0.0, ROBOT, (2.0, 0.0))
    assert local.planned and local.margin_used_m == pytest.approx(0.02)
    assert path[-1] == pytest.approx((2.0, 0.0))
    narrow = LocalPlanner(margin_m=0.02, safe_margin_m=0.07)
    wall_with_gap(narrow, 1.0, -0.15, 0.15)         # narrower than the body: no way at all
    assert narrow.replan(0.0, ROBOT, (2.0, 0.0)) is None and narrow.margin_used_m is None


def test_a_plan_keeps_to_the_way_being_driven_unless_another_is_clearly_cheaper():
    # a post at (2, 0) between start and goal: two ways round it, one each side
    def side_of(path):
        return np.sign(np.mean(path[:, 1][np.abs(path[:, 0] - 2.0) < 0.2]))
    local = LocalPlanner()
    occupy(local, ring((2.0, 0.0), 0.3))
    first = local.replan(0.0, ROBOT, (4.0, 0.0))
    side = side_of(first)
    # then a second post beside that way makes it a little dearer than the other one
    occupy(local, [(2.0, side * 1.3)])
    local.keeper.reset()
    assert side_of(local.replan(0.2, ROBOT, (4.0, 0.0))) == -side       # from scratch: swaps
    local.keeper.path_xy = first                     # driving the first way: keeps to it
    assert side_of(local.replan(0.4, ROBOT, (4.0, 0.0))) == side


def test_the_give_up_watch_fires_only_after_no_new_best_for_its_timeout():
    from warmup_project.control.local_planner import GiveUpWatch
    watch = GiveUpWatch(timeout_s=10.0, progress_m=0.3)
    assert not watch.update(0.0, 3.0)
    # swinging between two ways in, never 0.3 m nearer than the first try got
    t, fired = 0.0, None
    while fired is None and t < 60.0:
        t += 0.5
        if watch.update(t, 2.0 + 0.25 * math.sin(t)) and fired is None:
            fired = t
    assert fired is not None and 10.0 <= fired <= 22.0
    # a long detour that gets nearer in the end keeps it quiet
    watch = GiveUpWatch(timeout_s=15.0, progress_m=0.3)
    distances = [3.0 + 0.1 * k for k in range(28)] + [5.8 - 0.2 * k for k in range(25)]
    assert not any(watch.update(0.25 * k, d) for k, d in enumerate(distances))
    assert not GiveUpWatch(timeout_s=0.0, progress_m=0.3).update(100.0, 1.0)


def test_a_path_kept_from_a_sub_goal_goes_on_to_the_goal_once_it_is_in_the_window():
    local = LocalPlanner()
    grid = local.grid
    edge_x = float(grid.cell_to_world((grid.n - 1, 0))[0])
    goal = (edge_x + 0.5 * grid.resolution_m + 0.01, 0.01)       # just outside the window
    first = local.replan(0.0, ROBOT, goal)
    assert local.clipped and np.hypot(*(first[-1] - goal)) > 0.02
    robot = (1.5, 0.0, 0.0)                                      # the window has moved on
    path = local.replan(0.2, robot, goal)
    assert not local.clipped
    assert path[-1] == pytest.approx(goal)                       # not the old border cell


def test_a_kept_border_path_is_not_extended_to_a_goal_no_plan_reaches():
    local = LocalPlanner()
    grid = local.grid
    edge_x = float(grid.cell_to_world((grid.n - 1, 0))[0])
    goal = np.array((edge_x + 0.8, 0.01))                     # 0.8 m beyond the window
    local.replan(0.0, ROBOT, goal)
    assert local.clipped
    robot = (1.5, 0.0, 0.0)
    grid.follow(robot)                                         # the goal comes in the window
    occupy(local, ring(goal, 0.4))                             # ...shut in a ring
    path = local.replan(0.2, robot, goal)
    assert not local.clipped and not local.planned
    assert path is not None                                    # the free border path is kept,
    assert np.hypot(*(path[-1] - goal)) > 0.5                  # not drawn on through the ring
