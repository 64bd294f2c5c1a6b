"""The simulator's missing returns against the real Neato's, read from ../shared/bags.

The bags are found at <repo root>/../shared/bags, or at $WARMUP_BAGS; the test
skips with a message when they are absent. It needs the rosbag Python package but
no ROS master.

Statistics (the same code for both): the fraction of the 360 distinct beams that
are missing, and the lengths of the runs of missing beams, taken round the circle.
Tolerances, and why:
  - fraction +-0.06: the recordings' per-bag means range from 0.60 to 0.82 (the
    two highest are the still-robot bags, where a person or a chair fills the
    view), a spread of about +-0.07 around the pooled mean; a simulator within
    0.06 of the pooled figure is as close as one real room is to another.
  - median run length +-2 beams: the per-bag medians are 6 to 10.
  - 90th percentile run length within 25 %: the per-bag values of the moving-robot
    bags are 43 to 63 (about +-20 % around 52).
The pool is the moving recordings' (tools/sim_vs_bags.py pools them the same way): each
still recording is one pose scanned over 200 times, which would weigh a quarter of the
pool with what one spot of one room shows.
The simulator is measured as tools/sim_vs_bags.py measures it: from poses spread
over the free space of the room, corridor and person worlds (the missing beams
belong to the surfaces, so one small room alone has too few of them to show the
recordings' spread of runs).
"""
import glob
import os

import numpy as np
import pytest

from warmup_project.geometry import Pose2D
from warmup_project.sim.laser import Laser
from warmup_project.world import load_world
from warmup_project.tools.scan_stats import (DISTINCT_BEAMS, STILL_RECORDINGS, circular_runs,
                                             missing_mask)

from conftest import bags_dir  # noqa: E402

BAGS = bags_dir()
SIM_SCANS = 200             # per world
SIM_WORLDS = ('room', 'corridor', 'person')
SEED = 11
FRACTION_TOLERANCE = 0.06
MEDIAN_RUN_TOLERANCE_BEAMS = 2
P90_RUN_TOLERANCE = 0.25
POSE_CLEARANCE_M = 0.3     # a pose keeps this far from every wall


def statistics(scans):
    """(mean missing fraction, median run, 90th percentile run) over scans of ranges."""
    fractions, runs = [], []
    for ranges in scans:
        missing = missing_mask(ranges, DISTINCT_BEAMS)
        fractions.append(missing.mean())
        runs += circular_runs(missing)
    return float(np.mean(fractions)), float(np.median(runs)), float(np.percentile(runs, 90))


def real_scans():
    rosbag = pytest.importorskip('rosbag', reason='the rosbag Python package is not installed')
    paths = sorted(glob.glob(os.path.join(BAGS, '*.bag')))
    if not paths:
        pytest.skip('no recordings at %s (set WARMUP_BAGS to the folder of the .bag files)'
                    % os.path.abspath(BAGS))
    scans = []
    for path in paths:
        if os.path.splitext(os.path.basename(path))[0] in STILL_RECORDINGS:
            continue            # one pose each: not a spread of poses like the simulator's
        with rosbag.Bag(path) as bag:
            scans += [msg.ranges for _, msg, _ in bag.read_messages(topics=['/scan'])]
    return scans


def inside(world, x, y):
    """Even-odd rule over the wall segments (inside a room, outside a corridor's island)."""
    x1, y1, x2, y2 = world.segments.T
    straddles = (y1 > y) != (y2 > y)
    with np.errstate(divide='ignore', invalid='ignore'):
        cross_x = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return bool(np.count_nonzero(straddles & (cross_x > x)) % 2)


def simulated_scans():
    rng = np.random.default_rng(SEED)
    scans = []
    for i, name in enumerate(SIM_WORLDS):
        world = load_world(name)
        laser = Laser(np.random.default_rng(SEED + 1 + i))
        points = world.segments.reshape(-1, 2)
        lo, hi = points.min(axis=0), points.max(axis=0)
        while len(scans) < SIM_SCANS * (i + 1):
            x, y = rng.uniform(lo, hi)
            if inside(world, x, y) and world.distance_to_nearest(x, y) >= POSE_CLEARANCE_M:
                scans.append(laser.scan(world, Pose2D(x, y, rng.uniform(-np.pi, np.pi))))
    return scans


def test_missing_returns_match_the_recordings():
    real = statistics(real_scans())
    sim = statistics(simulated_scans())
    message = 'real: fraction %.3f, median run %.0f, p90 run %.0f; sim: %.3f, %.0f, %.0f' \
        % (real + sim)
    assert abs(sim[0] - real[0]) <= FRACTION_TOLERANCE, message
    assert abs(sim[1] - real[1]) <= MEDIAN_RUN_TOLERANCE_BEAMS, message
    assert abs(sim[2] - real[2]) <= P90_RUN_TOLERANCE * real[2], message
