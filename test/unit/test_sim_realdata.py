"""The simulator's missing returns against the real Neato's, read from ../shared/bags.

The bags are found at <repo root>/../shared/bags, or at $WARMUP_BAGS; the test
skips with a message when they are absent. It needs the rosbag Python package but
no ROS master.

Statistics (the same code for both): the fraction of the 360 distinct beams that
are missing, and the lengths of the runs of missing beams, taken round the circle.
Tolerances, and why:
  - fraction +-0.06: the recordings' per-bag means range from 0.60 to 0.82 (the
    two highest are the still-robot bags, where a person or a chair fills the
    view), a spread of about +-0.07 around the pooled mean 0.69; a simulator
    within 0.06 of the pooled figure is as close as one real room is to another.
  - median run length +-2 beams: the per-bag medians are 6 to 10.
  - 90th percentile run length within 25 %: the per-bag values of the moving-robot
    bags are 43 to 63 (about +-20 % around 52); the still-robot bags have a few
    very long runs over empty space, which the pooled figure averages in.
The simulator is measured in the room world from poses spread over the room,
which, like the recordings' rooms, keeps every wall within the laser's 5 m.
"""
import glob
import os

import numpy as np
import pytest

from warmup_project.geometry import Pose2D
from warmup_project.sim.laser import Laser
from warmup_project.sim.world import load_world
from warmup_project.tools.scan_stats import DISTINCT_BEAMS, circular_runs, missing_mask

from conftest import bags_dir  # noqa: E402

BAGS = bags_dir()
SIM_SCANS = 400
SEED = 11
FRACTION_TOLERANCE = 0.06
MEDIAN_RUN_TOLERANCE_BEAMS = 2
P90_RUN_TOLERANCE = 0.25
POSE_SPREAD_M = 1.2        # robot poses drawn within +-this of the room's centre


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
        with rosbag.Bag(path) as bag:
            scans += [msg.ranges for _, msg, _ in bag.read_messages(topics=['/scan'])]
    return scans


def simulated_scans():
    world = load_world('room')
    rng = np.random.default_rng(SEED)
    laser = Laser(np.random.default_rng(SEED + 1))
    scans = []
    for _ in range(SIM_SCANS):
        x, y = rng.uniform(-POSE_SPREAD_M, POSE_SPREAD_M, 2)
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
