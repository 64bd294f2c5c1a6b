"""The local occupancy grid (perception/occupancy.py): what a synthetic scan marks, and forgets."""
import math
import time

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import compose
from warmup_project.perception import occupancy
from warmup_project.perception.occupancy import LocalGrid

AT_ORIGIN = (0.0, 0.0, 0.0)
NO_OFFSET = (0.0, 0.0, 0.0)      # a laser at base_link's origin, facing forward
ANGLES = dict(angle_min_rad=neato.SCAN_ANGLE_MIN_RAD, angle_increment_rad=neato.SCAN_INCREMENT_RAD)
WALL_X_M = 2.02                  # mid-cell, so that no return falls on a cell boundary


def scan_of_segments(laser_pose_odom, segments):
    """A Neato-like scan (361 beams) of line segments seen from a laser pose in odom.

    Beams that hit nothing, or hit beyond the laser's range, hold NO_RETURN (0.0)."""
    lx, ly, lyaw = laser_pose_odom
    ranges = np.full(neato.SCAN_BEAMS, neato.NO_RETURN)
    for i in range(neato.SCAN_BEAMS):
        a = lyaw + neato.SCAN_ANGLE_MIN_RAD + i * neato.SCAN_INCREMENT_RAD
        dx, dy = math.cos(a), math.sin(a)
        best = math.inf
        for (ax, ay), (bx, by) in segments:
            ex, ey = bx - ax, by - ay
            den = dx * ey - dy * ex
            if abs(den) < 1e-12:
                continue
            t = ((ax - lx) * ey - (ay - ly) * ex) / den       # along the beam
            u = ((ax - lx) * dy - (ay - ly) * dx) / den       # along the segment
            if t > 0.0 and 0.0 <= u <= 1.0:
                best = min(best, t)
        if best <= neato.SCAN_RANGE_MAX_M:
            ranges[i] = best
    return ranges


def wall(x_m, y0_m=-1.0, y1_m=1.0):
    return ((x_m, y0_m), (x_m, y1_m))


def cell_value(grid, array, xy):
    ix, iy = grid.world_to_cell(xy)
    return array[ix, iy]


def test_a_wall_ahead_is_occupied_the_space_before_it_free_behind_it_unknown():
    grid = LocalGrid()
    grid.update(AT_ORIGIN, NO_OFFSET, scan_of_segments(AT_ORIGIN, [wall(WALL_X_M)]), **ANGLES)
    occ, free, unknown = grid.occupied(), grid.free(), grid.unknown()
    for y in (-0.8, -0.3, 0.0, 0.4, 0.9):
        assert cell_value(grid, occ, (WALL_X_M, y))
        for x in (0.5, 1.0, 1.5, 1.9):
            assert cell_value(grid, free, (x, y * x / WALL_X_M)), (x, y)
    for xy in ((2.5, 0.0), (3.5, 0.5), (-1.0, 0.0), (0.0, -2.0)):
        assert cell_value(grid, unknown, xy), xy
    assert occ.sum() == pytest.approx(2.0 / grid.resolution_m, abs=3)   # one cell thick


def test_the_laser_pose_and_the_robot_pose_place_the_wall_in_odom():
    robot = (1.0, 2.0, math.pi / 2)                    # facing +y
    laser_odom = compose(robot, neato.LASER_POSE)
    segment = ((0.0, 4.02), (2.0, 4.02))               # 2 m ahead of the robot
    grid = LocalGrid()
    grid.update(robot, neato.LASER_POSE, scan_of_segments(laser_odom, [segment]), **ANGLES)
    assert cell_value(grid, grid.occupied(), (1.0, 4.02))
    assert cell_value(grid, grid.free(), (1.0, 3.0))
    assert not grid.occupied()[:, :grid.world_to_cell((0.0, 4.0))[1]].any()


@pytest.mark.parametrize('missing', [0.0, float('nan'), float('inf'), 0.1, 6.0, -1.0])
def test_missing_beams_clear_nothing(missing):
    grid = LocalGrid()
    grid.update(AT_ORIGIN, NO_OFFSET, np.full(neato.SCAN_BEAMS, missing), **ANGLES)
    assert not grid.logodds.any()
    assert grid.unknown().all()


def test_a_missing_beam_does_not_erase_what_was_seen():
    grid = LocalGrid()
    seen = scan_of_segments(AT_ORIGIN, [wall(WALL_X_M)])
    grid.update(AT_ORIGIN, NO_OFFSET, seen, **ANGLES)
    before = grid.logodds.copy()
    dropped = seen.copy()
    dropped[::2] = 0.0                                 # half the beams lost, as on a dark wall
    dropped[1::4] = np.nan
    grid.update(AT_ORIGIN, NO_OFFSET, np.zeros(neato.SCAN_BEAMS), **ANGLES)
    assert np.array_equal(grid.logodds, before)
    grid.update(AT_ORIGIN, NO_OFFSET, dropped, **ANGLES)
    assert cell_value(grid, grid.occupied(), (WALL_X_M, 0.0))
    assert np.all(grid.occupied() >= (before > grid.occupied_logodds))


def test_a_person_who_walks_away_fades():
    grid = LocalGrid()
    person = scan_of_segments(AT_ORIGIN, [wall(1.02, -0.15, 0.15), wall(3.02, -2.0, 2.0)])
    for _ in range(20):                                # stood there for 4 s: saturated
        grid.update(AT_ORIGIN, NO_OFFSET, person, **ANGLES)
    assert cell_value(grid, grid.occupied(), (1.02, 0.0))
    gone = scan_of_segments(AT_ORIGIN, [wall(3.02, -2.0, 2.0)])
    scans = 0
    while cell_value(grid, grid.occupied(), (1.02, 0.0)):
        grid.update(AT_ORIGIN, NO_OFFSET, gone, **ANGLES)
        scans += 1
        assert scans <= 5, 'still occupied after 1 s of seeing through it'
    for _ in range(3):
        grid.update(AT_ORIGIN, NO_OFFSET, gone, **ANGLES)
    assert cell_value(grid, grid.free(), (1.02, 0.0))
    assert cell_value(grid, grid.occupied(), (3.02, 0.0))
    print('\nan occupied cell fades after %d scans seen free' % scans)


def test_the_window_follows_the_robot_and_keeps_cells_in_place_in_odom():
    grid = LocalGrid(size_m=8.0, recentre_margin_m=1.0)
    grid.update(AT_ORIGIN, NO_OFFSET,
                scan_of_segments(AT_ORIGIN, [wall(WALL_X_M), wall(-3.52)]), **ANGLES)
    assert grid.contains((-3.52, 0.0)) and cell_value(grid, grid.occupied(), (-3.52, 0.0))
    origin = grid.origin_cell.copy()
    grid.update((0.9, 0.0, 0.0), NO_OFFSET, np.zeros(neato.SCAN_BEAMS), **ANGLES)
    assert np.array_equal(grid.origin_cell, origin)    # within the margin: no move
    grid.update((1.5, 0.3, 0.0), NO_OFFSET, np.zeros(neato.SCAN_BEAMS), **ANGLES)
    assert not np.array_equal(grid.origin_cell, origin)
    assert grid.centre_xy() == pytest.approx((1.5, 0.3), abs=grid.resolution_m)
    assert cell_value(grid, grid.occupied(), (WALL_X_M, 0.5))     # still there, in odom
    assert cell_value(grid, grid.free(), (1.0, 0.0))
    assert not grid.contains((-3.52, 0.0))             # fell off the window
    assert grid.unknown()[-10:, :].all()               # the new cells ahead are unknown
    assert grid.world_to_cell(grid.cell_to_world((7, 9))) == pytest.approx((7, 9))
    grid.update(AT_ORIGIN, NO_OFFSET, np.zeros(neato.SCAN_BEAMS), **ANGLES)
    assert grid.contains((-3.52, 0.0))
    assert cell_value(grid, grid.unknown(), (-3.52, 0.0))          # forgotten, not remembered


def test_inflation_is_every_cell_within_the_radius_of_an_occupied_one():
    grid = LocalGrid()
    assert not grid.inflated(1.0).any() and np.isinf(grid.distance_to_occupied()).all()
    ranges = np.zeros(neato.SCAN_BEAMS)
    ranges[180] = 1.02                                 # one return, straight ahead
    grid.update(AT_ORIGIN, NO_OFFSET, ranges, **ANGLES)
    assert grid.occupied().sum() == 1
    spot = grid.cell_to_world(np.argwhere(grid.occupied())[0])
    radius_m = neato.ROBOT_RADIUS_M + 0.05
    cells = np.indices((grid.n, grid.n)).reshape(2, -1).T
    centre_gap = np.hypot(*(grid.cell_to_world(cells) - spot).T).reshape(grid.n, grid.n)
    assert np.array_equal(grid.inflated(radius_m), centre_gap <= radius_m)
    assert grid.distance_to_occupied() == pytest.approx(centre_gap)


def test_the_numpy_distance_transform_matches_the_exact_one():
    rng = np.random.RandomState(3)
    mask = rng.rand(60, 45) < 0.02
    brute = np.array([[np.min(np.hypot(*(np.argwhere(mask) - (i, j)).T)) for j in range(45)]
                      for i in range(60)])
    assert occupancy.distance_transform_numpy(mask) == pytest.approx(brute)
    assert occupancy.distance_transform(mask) == pytest.approx(brute)


def test_an_update_of_361_beams_is_fast():
    room = [((-3.0, -2.5), (3.5, -2.5)), ((3.5, -2.5), (3.5, 2.5)),
            ((3.5, 2.5), (-3.0, 2.5)), ((-3.0, 2.5), (-3.0, -2.5))]
    grid = LocalGrid()
    ranges = scan_of_segments(AT_ORIGIN, room)
    assert np.count_nonzero(ranges) == neato.SCAN_BEAMS
    grid.update(AT_ORIGIN, NO_OFFSET, ranges, **ANGLES)
    runs = 50
    t0, c0 = time.perf_counter(), time.process_time()
    for k in range(runs):
        grid.update((0.01 * k, 0.0, 0.01 * k), NO_OFFSET, ranges, **ANGLES)
    update_ms = (time.perf_counter() - t0) / runs * 1e3
    update_cpu_ms = (time.process_time() - c0) / runs * 1e3
    c0 = time.process_time()
    for _ in range(runs):
        occupancy.distance_transform(grid.occupied())
    edt_ms = (time.process_time() - c0) / runs * 1e3
    c0 = time.process_time()
    for _ in range(runs // 10):
        occupancy.distance_transform_numpy(grid.occupied())
    numpy_edt_ms = (time.process_time() - c0) / (runs // 10) * 1e3
    print('\nLocalGrid.update, 361 beams in a 6.5 x 5 m room, %dx%d cells: %.2f ms (%.2f ms CPU); '
          'distance transform %.2f ms CPU (numpy fallback %.2f ms CPU)'
          % (grid.n, grid.n, update_ms, update_cpu_ms, edt_ms, numpy_edt_ms))


def test_rays_clear_nothing_past_the_clearing_range():
    grid = LocalGrid()
    near = scan_of_segments(AT_ORIGIN, [wall(3.02, -0.1, 0.1), wall(4.02, -2.0, 2.0)])
    grid.update(AT_ORIGIN, NO_OFFSET, near, **ANGLES)
    assert cell_value(grid, grid.occupied(), (3.02, 0.0))
    # the post is gone, and rays pass where it stood, 3 m out: beyond 2.5 m they clear nothing
    gone = scan_of_segments(AT_ORIGIN, [wall(4.02, -2.0, 2.0)])
    for _ in range(10):
        grid.update(AT_ORIGIN, NO_OFFSET, gone, **ANGLES)
    assert cell_value(grid, grid.occupied(), (3.02, 0.0))
    assert cell_value(grid, grid.free(), (2.02, 0.0))
    assert occupancy.CLEAR_RANGE_M == 2.5
    wide = LocalGrid(clear_range_m=10.0)
    wide.update(AT_ORIGIN, NO_OFFSET, near, **ANGLES)
    for _ in range(10):
        wide.update(AT_ORIGIN, NO_OFFSET, gone, **ANGLES)
    assert not cell_value(wide, wide.occupied(), (3.02, 0.0))


def test_grow_widens_a_mask_by_its_cells_and_no_further():
    from warmup_project.perception.occupancy import grow
    mask = np.zeros((9, 9), dtype=bool)
    mask[4, 4] = True
    grown = grow(mask, 2)
    assert grown[4, 6] and grown[2, 4] and grown[5, 5]          # 2 along an axis, a diagonal
    assert not grown[4, 7] and not grown[6, 5] and not grown[7, 7]
    assert not grow(mask, 0)[4, 5] and grow(mask, 0)[4, 4]
    assert not grow(np.zeros((3, 3), dtype=bool), 2).any()
