"""ScanMatcher (perception/scan_match.py): a scan laid over the grid from a drifted pose is
moved back to where it was seen from, and a scan that says nothing leaves the pose alone."""
import math

import numpy as np
import pytest

from warmup_project.geometry import to_local_array
from warmup_project.perception.occupancy import LocalGrid
from warmup_project.perception.scan_match import ScanMatcher


C = 0.025          # the grid's cell centres lie at 0.025 m + k 0.05 m: walls drawn on them
# (the field's minimum is at the centres of the cells a wall's points fell in, so a match is
# good to half a cell, 0.025 m; in a run the map and the scans see the same surfaces)


def room_points(step_m=0.03):
    """A 4 x 3 m room's walls round the origin and a 0.4 m box in it, as odom points."""
    xs, ys = np.arange(-2.0, 2.0, step_m), np.arange(-1.5, 1.5, step_m)
    walls = [np.column_stack((xs, np.full_like(xs, y + C))) for y in (-1.5, 1.5)]
    walls += [np.column_stack((np.full_like(ys, x + C), ys)) for x in (-2.0, 2.0)]
    b = np.arange(0.6, 1.0, step_m)
    walls += [np.column_stack((b, np.full_like(b, 0.4 + C))),
              np.column_stack((np.full_like(b, 0.6 + C), b - 0.2))]
    return np.vstack(walls)


def grid_of(points):
    grid = LocalGrid()
    cells = grid.world_to_cell(points)
    grid.logodds[cells[:, 0], cells[:, 1]] = grid.max_logodds
    grid._distance = None
    return grid


def refine_many(matcher, grid, pose, points_base, times):
    for _ in range(times):
        pose = matcher.refine(grid.distance_to_occupied(), grid.world_to_cell, grid.resolution_m,
                              pose, points_base)
    return pose


def test_a_drifted_pose_is_brought_back_to_where_the_scan_was_seen_from():
    world = room_points()
    grid = grid_of(world)
    truth = np.array([0.1, -0.2, 0.3])
    seen = to_local_array(truth, room_points(step_m=0.05))    # other points, same walls
    matcher = ScanMatcher()
    pose = refine_many(matcher, grid, truth + (0.04, -0.03, 0.015), seen, 40)
    assert matcher.matched >= 100
    assert np.hypot(*(pose[:2] - truth[:2])) < 0.015
    assert abs(pose[2] - truth[2]) < math.radians(0.5)


def test_the_right_pose_stays_put():
    grid = grid_of(room_points())
    truth = np.array([-0.5, 0.3, -1.0])
    seen = to_local_array(truth, room_points(step_m=0.05))
    pose = refine_many(ScanMatcher(), grid, truth, seen, 40)
    assert np.hypot(*(pose[:2] - truth[:2])) < 0.01
    assert abs(pose[2] - truth[2]) < math.radians(0.3)


def test_a_long_wall_alone_corrects_only_across_it():
    xs = np.arange(-3.0, 3.0, 0.03)
    wall = np.column_stack((xs, np.full_like(xs, 1.0 + C)))
    grid = grid_of(wall)
    truth = np.array([0.0, 0.0, 0.0])
    seen = to_local_array(truth, wall[np.abs(wall[:, 0]) < 2.0])
    pose = refine_many(ScanMatcher(), grid, truth + (0.03, 0.03, 0.0), seen, 40)
    assert pose[1] == pytest.approx(0.0, abs=0.01)          # across the wall: corrected
    assert pose[0] == pytest.approx(0.03, abs=0.01)         # along it: nothing to go by


def test_too_few_points_near_the_map_leave_the_pose_alone():
    grid = grid_of(room_points())
    pose = np.array([0.0, 0.0, 0.0])
    far = np.array([[0.2, 0.1], [0.3, -0.1], [np.nan, 1.0]])   # nothing of the map, a NaN
    matcher = ScanMatcher()
    out = matcher.refine(grid.distance_to_occupied(), grid.world_to_cell, grid.resolution_m,
                         pose + 0.02, far)
    assert out == pytest.approx(pose + 0.02) and matcher.matched < matcher.min_points
    empty = LocalGrid()
    out = matcher.refine(empty.distance_to_occupied(), empty.world_to_cell, empty.resolution_m,
                         pose, to_local_array(pose, room_points()))
    assert out == pytest.approx(pose)
