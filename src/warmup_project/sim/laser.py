"""The Neato's laser: 361 beams cast into a world, with the real sensor's faults.

Beam i points at angle_min + i * increment in base_laser_link, which sits
LASER_POSE (0.1016 m behind the centre, turned by pi) in base_link; so ranges[i]
is the range i degrees counter-clockwise from the robot's front, and ranges[360]
repeats ranges[0], as on the robot. Ranges are measured from the laser.

Always (the real sensor's geometry): nothing nearer than MIN_VISIBLE_RANGE_M
(0.20 m) or farther than range_max (5 m) returns.

With noise (measured on the recordings in ../shared/bags, see tools in the tests):
  - range noise: Gaussian, RANGE_NOISE_SIGMA_M, then rounded to the 1 mm the
    driver reports. Consecutive scans of a still robot differ by a std of 5 to
    11 mm in the static bags, i.e. about 4 to 8 mm per scan;
  - missing returns in runs along the beam angle, which is what the recordings
    show: about 70 % of beams missing, missing runs with median 8 beams and 90th
    percentile ~52, runs of returns with median 5, 90th percentile ~28 and 99th 45. The
    model alternates runs of each kind with lognormal lengths fitted to those
    figures (MISS_RUN_*, HIT_RUN_*), starting at a random beam;
  - on top of chance, far and grazing beams return less often (the recordings'
    returns have a median range of 1.5 m and few beyond 4 m): a beam beyond
    FAR_START_M loses its return with a probability rising to FAR_DROP_MAX at
    range_max, and a beam hitting a surface at an incidence whose cosine is below
    GRAZING_COS loses it with GRAZING_DROP.
Without noise: exact ranges, every beam that hits something within range returns.

A missing beam reads `no_return`: 0.0 (the robot) or inf (the course's Gazebo).
No rospy here.
"""
import math

import numpy as np

from warmup_project.geometry import compose
from warmup_project.neato import (LASER_POSE, MIN_VISIBLE_RANGE_M, NO_RETURN, SCAN_ANGLE_MIN_RAD,
                                  SCAN_BEAMS, SCAN_INCREMENT_RAD, SCAN_RANGE_MAX_M)

RANGE_NOISE_SIGMA_M = 0.002       # a still robot's returns scatter 1.7 mm about each beam's median
RANGE_RESOLUTION_M = 0.001
# Lognormal run lengths in beams: median and log-space sigma. sigma = ln(p90 / median) / z90.
Z90 = 1.2816
MISS_RUN_MEDIAN_BEAMS = 7.5
MISS_RUN_SIGMA = math.log(52.0 / 8.0) / Z90
HIT_RUN_MEDIAN_BEAMS = 5.0
HIT_RUN_SIGMA = math.log(28.0 / 5.0) / Z90
HIT_RUN_MAX_BEAMS = 45      # the recordings' runs of returns have a light tail (99th pct 45)
MISS_RUN_MAX_BEAMS = 285    # the longest missing run in a recorded scan that has returns
FAR_START_M = 3.5
FAR_DROP_MAX = 0.8
GRAZING_COS = 0.2           # incidence beyond about 78 degrees from the normal
GRAZING_DROP = 0.7
RUNS_PER_DRAW = 64          # run lengths drawn at once; more are drawn if they fall short


class Laser(object):
    """Casts the Neato's beams. scan(world, robot_pose, legs) -> numpy (361,) ranges."""

    def __init__(self, rng=None, noise=True, no_return=NO_RETURN, range_max_m=SCAN_RANGE_MAX_M,
                 min_visible_m=MIN_VISIBLE_RANGE_M):
        self.rng = rng if rng is not None else np.random.default_rng()
        self.noise = bool(noise)
        self.no_return = float(no_return)
        self.range_max_m = range_max_m
        self.min_visible_m = min_visible_m
        # beams 0..359 are distinct; beam 360 repeats beam 0
        self.beam_angles_rad = SCAN_ANGLE_MIN_RAD + SCAN_INCREMENT_RAD * np.arange(SCAN_BEAMS - 1)

    def true_ranges(self, world, robot_pose, legs=None):
        """(range_m, cos_incidence) of the 360 distinct beams, exact, inf where nothing is hit."""
        lx, ly, lyaw = compose(robot_pose, LASER_POSE)
        return world.cast_rays(lx, ly, lyaw + self.beam_angles_rad, legs)

    def scan(self, world, robot_pose, legs=None):
        """The 361 ranges a scan from robot_pose (world frame) reports."""
        ranges, cos_inc = self.true_ranges(world, robot_pose, legs)
        seen = (ranges >= self.min_visible_m) & (ranges <= self.range_max_m)
        if self.noise:
            ranges = ranges + self.rng.normal(0.0, RANGE_NOISE_SIGMA_M, size=ranges.shape)
            ranges = np.round(ranges / RANGE_RESOLUTION_M) * RANGE_RESOLUTION_M
            seen &= ~self.dropout(ranges, cos_inc)
            seen &= (ranges >= self.min_visible_m) & (ranges <= self.range_max_m)
        out = np.where(seen, ranges, self.no_return)
        return np.append(out, out[0])

    def dropout(self, ranges, cos_inc):
        """Boolean mask of the beams that lose their return: runs by chance, far, grazing."""
        n = len(ranges)
        lost = self.dropout_runs(n)
        chance = self.rng.random(n)
        far = np.clip((ranges - FAR_START_M) / (self.range_max_m - FAR_START_M), 0.0, 1.0)
        lost |= chance < far * FAR_DROP_MAX
        lost |= (cos_inc < GRAZING_COS) & (chance < GRAZING_DROP)
        return lost

    def dropout_runs(self, n):
        """Mask of n beams: alternate runs of missing and present, lognormal lengths."""
        lengths = []
        total = 0
        while total < 2 * n:
            miss = self.rng.lognormal(math.log(MISS_RUN_MEDIAN_BEAMS), MISS_RUN_SIGMA, RUNS_PER_DRAW)
            hit = self.rng.lognormal(math.log(HIT_RUN_MEDIAN_BEAMS), HIT_RUN_SIGMA, RUNS_PER_DRAW)
            hit = np.minimum(hit, HIT_RUN_MAX_BEAMS)
            miss = np.minimum(miss, MISS_RUN_MAX_BEAMS)
            pair = np.ceil(np.column_stack((miss, hit)).ravel()).astype(int)
            lengths.append(pair)
            total += int(pair.sum())
        lengths = np.concatenate(lengths)
        states = np.resize([True, False], len(lengths))
        mask = np.repeat(states, lengths)
        start = int(self.rng.integers(0, len(mask) - n + 1))
        return mask[start:start + n].copy()
