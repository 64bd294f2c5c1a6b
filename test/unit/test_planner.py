"""The local planner (control/planner.py): A* over the cost grid, and the keeper's hysteresis."""
import math
import time

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control import planner
from warmup_project.control.planner import PathKeeper, cost_grid, plan
from warmup_project.perception import occupancy
from warmup_project.perception.occupancy import LocalGrid

RES_M = 0.05
INFLATE_M = neato.ROBOT_RADIUS_M + 0.05     # the robot's radius plus a margin: 0.215 m
N = 100                                     # a 5 m square


def costs(occupied, **kwargs):
    return cost_grid(occupancy.distance_transform(occupied) * RES_M, INFLATE_M, **kwargs)


def wall_across(ix, gaps=(), n=N):
    """A one-cell wall along iy at ix, with gaps [lo, hi) of free cells."""
    occ = np.zeros((n, n), dtype=bool)
    occ[ix, :] = True
    for lo, hi in gaps:
        occ[ix, lo:hi] = False
    return occ


def crossings(path, ix):
    return [c[1] for c in path if c[0] == ix]


def assert_a_clear_path(path, cost, start, goal):
    assert path is not None
    assert path[0] == start and path[-1] == goal
    steps = np.abs(np.diff(np.array(path), axis=0))
    assert steps.max() == 1 and steps.sum(axis=1).min() >= 1       # 8-connected, no jumps
    assert all(cost[c] < planner.INFLATED_COST for c in path)


def test_in_free_space_the_path_is_the_straight_line():
    cost = costs(np.zeros((N, N), dtype=bool))
    path = plan(cost, (10, 50), (90, 50))
    assert path == [(ix, 50) for ix in range(10, 91)]
    diagonal = plan(cost, (10, 10), (50, 50))
    assert diagonal == [(k, k) for k in range(10, 51)]
    assert plan(cost, (20, 20), (20, 20)) == [(20, 20)]


def test_the_path_goes_round_a_wall():
    occ = np.zeros((N, N), dtype=bool)
    occ[50, 30:70] = True
    cost = costs(occ)
    path = plan(cost, (30, 50), (70, 50))
    assert_a_clear_path(path, cost, (30, 50), (70, 50))
    margin = int(INFLATE_M / RES_M)
    assert all(iy < 30 - margin or iy >= 70 + margin for iy in crossings(path, 50))
    assert len(path) < 2 * 40                      # round one end, not a tour of the window


@pytest.mark.parametrize('gap_cells', [10, 12])
def test_the_path_goes_through_a_gap_wider_than_the_inflated_robot(gap_cells):
    lo = 45
    cost = costs(wall_across(50, [(lo, lo + gap_cells)]))
    path = plan(cost, (20, 30), (80, 70))
    assert_a_clear_path(path, cost, (20, 30), (80, 70))
    assert all(lo <= iy < lo + gap_cells for iy in crossings(path, 50))


@pytest.mark.parametrize('gap_cells', [5, 6, 7])
def test_no_path_through_a_gap_narrower_than_the_inflated_robot(gap_cells):
    # 7 free cells: 0.40 m between the walls' cell centres, wider than the robot (0.33 m)
    # but not than the robot and its margins (0.43 m)
    cost = costs(wall_across(50, [(45, 45 + gap_cells)]))
    assert plan(cost, (20, 30), (80, 70)) is None


def enclosure(centre, radius_cells, n=N):
    ii, jj = np.indices((n, n))
    ring = np.abs(np.hypot(ii - centre[0], jj - centre[1]) - radius_cells) < 0.75
    return ring


@pytest.mark.parametrize('with_scipy', [True, False])
def test_an_enclosed_goal_has_no_path(monkeypatch, with_scipy):
    if not with_scipy:
        monkeypatch.setattr(planner, '_ndimage', None)   # the search exhausts the window
    cost = costs(enclosure((70, 50), 12))
    assert cost[70, 50] < planner.INFLATED_COST          # the goal itself is in the open
    t0 = time.perf_counter()
    assert plan(cost, (20, 50), (70, 50)) is None
    print('\nenclosed goal, %dx%d cells, %s: None in %.1f ms'
          % (N, N, 'components check' if with_scipy else 'exhaustive search',
             (time.perf_counter() - t0) * 1e3))
    assert plan(cost, (70, 50), (20, 50)) is None        # an enclosed start too


def test_a_goal_in_an_obstacle_or_its_inflation_has_no_path():
    occ = np.zeros((N, N), dtype=bool)
    occ[60:64, 40:60] = True
    cost = costs(occ)
    assert plan(cost, (20, 50), (62, 50)) is None                      # in the obstacle
    assert plan(cost, (20, 50), (58, 50)) is None                      # 0.1 m from it
    assert plan(cost, (20, 50), (60 - 5, 50)) is not None              # 0.25 m from it
    assert plan(cost, (20, 50), (N, 50)) is None                       # off the window
    assert plan(cost, (-1, 50), (20, 50)) is None


def test_of_two_gaps_the_wider_wins_when_clearance_counts():
    narrow, wide = (36, 45), (50, 74)           # 0.45 m on the straight line; 1.2 m aside
    occ = wall_across(50, [narrow, wide])
    start, goal = (2, 40), (97, 40)
    shortest = plan(costs(occ, clearance_weight=0.0), start, goal)
    assert all(narrow[0] <= iy < narrow[1] for iy in crossings(shortest, 50))
    roomy = plan(costs(occ), start, goal)
    assert all(wide[0] <= iy < wide[1] for iy in crossings(roomy, 50))


def test_a_robot_standing_in_the_inflation_gets_a_way_out_of_it_but_not_through_the_wall():
    occ = np.zeros((N, N), dtype=bool)
    occ[50, 20:80] = True
    cost = costs(occ)
    start = (46, 50)                            # 0.2 m from the wall: inside the margin
    assert cost[start] == planner.INFLATED_COST
    path = plan(cost, start, (20, 50))
    assert path is not None and path[-1] == (20, 50)
    leaving = [c for c in path if cost[c] >= planner.INFLATED_COST]
    assert leaving == path[:len(leaving)] and len(leaving) <= 2       # straight out, then open
    beyond = plan(cost, start, (70, 50))        # the other side: round the end, not through
    assert beyond is not None and all(c[1] < 20 or c[1] >= 80 for c in beyond if c[0] == 50)
    assert plan(cost, (49, 50), (20, 50)) is None                      # touching it: lethal


# --- the keeper ------------------------------------------------------------------------

ORIGIN_M = -2.5                                  # the window's corner in odom


def to_cell(xy):
    return np.floor((np.asarray(xy, dtype=float) - ORIGIN_M) / RES_M).astype(int)


def polyline(*corners, step_m=RES_M):
    pts = [corners[0]]
    for a, b in zip(corners[:-1], corners[1:]):
        k = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / step_m)))
        pts += [(a[0] + (b[0] - a[0]) * i / k, a[1] + (b[1] - a[1]) * i / k)
                for i in range(1, k + 1)]
    return np.array(pts)


OPEN = costs(np.zeros((N, N), dtype=bool))
STRAIGHT = polyline((0.0, 0.0), (2.0, 0.0))


def test_the_keeper_keeps_its_path_when_a_new_one_is_only_a_little_cheaper():
    keeper = PathKeeper()
    bent = polyline((0.0, 0.0), (1.0, 0.2), (2.0, 0.0))     # 2 % longer
    assert np.array_equal(keeper.choose(bent, OPEN, to_cell, (0.0, 0.0)), bent)
    kept = keeper.choose(STRAIGHT, OPEN, to_cell, (0.0, 0.0))
    assert np.array_equal(kept, bent)
    kept = keeper.choose(STRAIGHT, OPEN, to_cell, (0.5, 0.12))     # driven on: trimmed
    assert np.hypot(*(kept[0] - (0.5, 0.1))) < 2 * RES_M and np.array_equal(kept[-1], (2, 0))


def test_the_keeper_takes_a_clearly_cheaper_path():
    keeper = PathKeeper()
    keeper.choose(polyline((0.0, 0.0), (1.0, 1.0), (2.0, 0.0)), OPEN, to_cell, (0.0, 0.0))
    assert np.array_equal(keeper.choose(STRAIGHT, OPEN, to_cell, (0.0, 0.0)), STRAIGHT)


def test_the_keeper_drops_a_blocked_path_even_for_a_dearer_one():
    keeper = PathKeeper()
    keeper.choose(STRAIGHT, OPEN, to_cell, (0.0, 0.0))
    occ = np.zeros((N, N), dtype=bool)
    occ[tuple(to_cell((1.0, 0.0)))] = True                      # someone steps onto it
    cost = costs(occ)
    detour = polyline((0.0, 0.0), (1.0, -0.6), (2.0, 0.0))
    assert np.array_equal(keeper.choose(detour, cost, to_cell, (0.0, 0.0)), detour)
    assert np.array_equal(keeper.choose(None, OPEN, to_cell, (0.0, 0.0)), detour)
    keeper.reset()
    keeper.choose(STRAIGHT, OPEN, to_cell, (0.0, 0.0))
    assert keeper.choose(None, cost, to_cell, (0.0, 0.0)) is None  # blocked and no other way


def margin_costs(occupied, margin_m):
    return cost_grid(occupancy.distance_transform(occupied) * RES_M,
                     neato.ROBOT_RADIUS_M + margin_m)


def test_a_tight_way_being_driven_is_kept_against_a_long_way_round_not_a_short_one():
    # two posts 4 cells either side of the straight path: free with 0.02 m to spare, not 0.07
    occ = np.zeros((N, N), dtype=bool)
    for y_m in (0.22, -0.18):
        occ[tuple(to_cell((1.0, y_m)))] = True
    safe, tight = margin_costs(occ, 0.07), margin_costs(occ, 0.02)
    assert planner.blocked(safe, to_cell, STRAIGHT)
    assert not planner.blocked(tight, to_cell, STRAIGHT)
    # from (0.8, 0), the straight way costs 2.2 by the tight grid (beside the posts), the ways
    # round 1.6 and 1.75 times that by the safe one
    short_way = polyline((0.8, 0.0), (0.75, 0.5), (1.3, 0.5), (2.0, 0.0))
    long_way = polyline((0.8, 0.0), (0.8, 1.0), (1.8, 1.0), (2.0, 0.0))
    keeper = PathKeeper(detour_factor=1.7)
    keeper.choose(STRAIGHT, tight, to_cell, (0.0, 0.0))
    kept = keeper.choose(long_way, safe, to_cell, (0.8, 0.0), tight_cost=tight)
    assert np.array_equal(kept[-1], (2, 0)) and np.abs(kept[:, 1]).max() < RES_M
    assert np.array_equal(keeper.choose(short_way, safe, to_cell, (0.8, 0.0),
                                        tight_cost=tight), short_way)
    # a way the tight margin shuts as well is dropped for any other
    keeper = PathKeeper()
    keeper.choose(STRAIGHT, tight, to_cell, (0.0, 0.0))
    occ[tuple(to_cell((1.5, 0.0)))] = True
    shut = margin_costs(occ, 0.02)
    assert np.array_equal(keeper.choose(long_way, margin_costs(occ, 0.07), to_cell, (0.0, 0.0),
                                        tight_cost=shut), long_way)


def test_the_keeper_replans_when_the_robot_strays_or_the_goal_moves():
    keeper = PathKeeper()
    bent = polyline((0.0, 0.0), (1.0, 0.2), (2.0, 0.0))
    keeper.choose(bent, OPEN, to_cell, (0.0, 0.0))
    off = polyline((0.0, 0.5), (2.0, 0.0))
    assert np.array_equal(keeper.choose(off, OPEN, to_cell, (0.0, 0.5)), off)   # pushed off it
    moved = polyline((0.0, 0.5), (2.0, 0.3))
    assert np.array_equal(keeper.choose(moved, OPEN, to_cell, (0.0, 0.5)), moved)


# --- with the grid, and how fast ----------------------------------------------------------

def test_a_scan_of_a_wall_gives_a_path_round_it_in_odom():
    grid = LocalGrid(centre_xy=(0.0, 0.0))
    angles = neato.SCAN_ANGLE_MIN_RAD + neato.SCAN_INCREMENT_RAD * np.arange(neato.SCAN_BEAMS)
    with np.errstate(divide='ignore'):
        ranges = 1.02 / np.cos(angles)
    ranges[(np.cos(angles) <= 0.0) | (np.abs(ranges * np.sin(angles)) > 0.8)] = neato.NO_RETURN
    for _ in range(3):
        grid.update((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), ranges, neato.SCAN_ANGLE_MIN_RAD,
                    neato.SCAN_INCREMENT_RAD)
    cost = cost_grid(grid.distance_to_occupied(), INFLATE_M)
    start, goal = grid.world_to_cell((0.0, 0.0)), grid.world_to_cell((2.0, 0.0))
    cells = plan(cost, tuple(start), tuple(goal))
    xy = grid.cell_to_world(cells)
    assert np.abs(xy[np.abs(xy[:, 0] - 1.02) < 0.1, 1]).min() > 0.8 + INFLATE_M - RES_M
    assert np.hypot(*(xy[-1] - (2.0, 0.0))) < RES_M


def test_one_plan_over_an_8_m_window_is_fast():
    n = 160
    ii, jj = np.indices((n, n))
    x, y = (ii + 0.5) * RES_M - 4.0, (jj + 0.5) * RES_M - 4.0
    occ = np.zeros((n, n), dtype=bool)
    for ox, oy, r in [(1.0, 0.0, 0.15), (1.5, 0.7, 0.15), (1.6, -0.6, 0.2), (2.3, 0.2, 0.15),
                      (2.6, -0.9, 0.15), (2.8, 0.9, 0.12), (0.8, -1.1, 0.15), (0.9, 1.2, 0.15)]:
        occ |= np.abs(np.hypot(x - ox, y - oy) - r) < 0.75 * RES_M      # worlds/obstacles.yaml
    cost = costs(occ)
    wall = costs(wall_across(80, [(0, 20), (140, 160)], n=n))           # a 6 m wall across
    for name, grid_cost, start, goal in (('obstacles field, 3.5 m', cost, (80, 80), (150, 80)),
                                         ('6 m wall across', wall, (20, 80), (140, 80))):
        t0, c0 = time.perf_counter(), time.process_time()
        path = plan(grid_cost, start, goal)
        wall_ms, cpu_ms = (time.perf_counter() - t0) * 1e3, (time.process_time() - c0) * 1e3
        assert_a_clear_path(path, grid_cost, start, goal)
        print('\nplan, %dx%d cells, %s: %.1f ms (%.1f ms CPU)' % (n, n, name, wall_ms, cpu_ms))


def test_an_enclosed_goal_is_answered_at_once_from_inside_the_inflation_too():
    occ = enclosure((70, 50), 12)
    occ[30, 20:80] = True
    cost = costs(occ)
    start = (26, 50)                            # 0.2 m from the wall
    assert cost[start] == planner.INFLATED_COST
    assert plan(cost, start, (70, 50)) is None
    assert plan(cost, start, (10, 50)) is not None
    assert plan(cost, start, (40, 50)) is not None      # round the wall


def test_the_search_box_gives_the_same_way_and_the_whole_grid_finds_one_round_it():
    free = costs(np.zeros((N, N), dtype=bool))
    assert plan(free, (10, 50), (90, 50), pad_cells=5) == plan(free, (10, 50), (90, 50))
    # a wall across all but the top: the box round start and goal (rows 15 to 25) holds no
    # way, so the search runs again over the whole grid and goes round through the top
    cost = costs(wall_across(50, [(88, N)]))
    boxed = plan(cost, (30, 20), (70, 20), pad_cells=5)
    assert_a_clear_path(boxed, cost, (30, 20), (70, 20))
    assert boxed == plan(cost, (30, 20), (70, 20))
    assert min(crossings(boxed, 50)) >= 88
    assert plan(costs(wall_across(50)), (30, 20), (70, 20), pad_cells=5) is None
