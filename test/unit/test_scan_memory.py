"""Points seen from an earlier pose, and the memory of recent scans (perception/scan_memory.py)."""
import math

import numpy as np
import pytest

from warmup_project.geometry import compose, to_local
from warmup_project.perception.scan_memory import ScanMemory, reframe_points


def test_reframe_points_is_the_point_in_odom_seen_from_the_new_pose():
    xy = np.array([[1.0, 0.0], [0.0, 2.0]])
    a, b = (1.0, 2.0, 0.3), (1.5, 1.0, -1.0)
    moved = reframe_points(xy, a, b)
    for p, q in zip(xy, moved):
        world = compose(a, (p[0], p[1], 0.0))
        assert to_local(b, world[:2]) == pytest.approx(tuple(q))
    assert reframe_points(xy, a, a) == pytest.approx(xy)


def test_memory_moves_old_points_into_the_current_frame_and_forgets_them():
    mem = ScanMemory(window_s=1.0)
    mem.add(0.0, (0.0, 0.0, 0.0), [(1.0, 0.0)])
    pts = mem.points(0.5, (0.5, 0.0, math.pi / 2))       # moved 0.5 m, turned left
    assert pts == pytest.approx(np.array([[0.0, -0.5]]), abs=1e-9)
    mem.add(0.8, (0.0, 0.0, 0.0), [(2.0, 0.0)])
    assert mem.points(1.6, (0.0, 0.0, 0.0)) == pytest.approx(np.array([[2.0, 0.0]]))


def test_memory_always_keeps_the_newest_scan():
    # a late scan is the controller's stale_s to judge: an empty memory would read as
    # "nothing anywhere" and let a follower drive on blind
    mem = ScanMemory(window_s=0.5)
    mem.add(10.0, (0.0, 0.0, 0.0), [(1.0, 0.0)])
    assert len(mem.points(10.8, (0.0, 0.0, 0.0))) == 1


def test_memory_takes_each_scan_once_and_keeps_several():
    mem = ScanMemory(window_s=1.0)
    for _ in range(3):                                   # a 10 Hz loop on a 5 Hz laser
        mem.add(0.0, (0.0, 0.0, 0.0), [(1.0, 0.0)])
    assert len(mem.points(0.1, (0.0, 0.0, 0.0))) == 1
    mem.add(0.2, (0.0, 0.0, 0.0), [(1.0, 0.5), (1.0, -0.5)])
    assert len(mem.points(0.3, (0.0, 0.0, 0.0))) == 3


def test_memory_drops_missing_points_and_forgets_when_time_goes_back():
    mem = ScanMemory(window_s=1.0)
    mem.add(5.0, (0.0, 0.0, 0.0), [(1.0, 0.0), (float('nan'), 0.0), (float('inf'), 1.0)])
    assert len(mem.points(5.0, (0.0, 0.0, 0.0))) == 1
    mem.add(1.0, (0.0, 0.0, 0.0), [(2.0, 0.0)])          # a sim reset
    assert mem.points(1.0, (0.0, 0.0, 0.0)) == pytest.approx(np.array([[2.0, 0.0]]))
