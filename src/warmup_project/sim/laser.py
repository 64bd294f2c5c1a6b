"""The Neato's laser: 361 beams cast into a world, with the real sensor's faults.

Beam i points at angle_min + i * increment in base_laser_link, which sits
LASER_POSE (0.1016 m behind the centre, turned by pi) in base_link; so ranges[i]
is the range i degrees counter-clockwise from the robot's front, and ranges[360]
repeats ranges[0], as on the robot. Ranges are measured from the laser.

Always (the real sensor's geometry): nothing nearer than min_visible_m (0.20 m)
or farther than range_max (5 m) returns.

With noise (measured on the recordings in ../shared/bags, tools/sim_vs_bags.py):
  - range noise: Gaussian, RANGE_NOISE_SIGMA_M, then rounded to the 1 mm the
    driver reports;
  - missing returns (dropouts='surface', this class's default; neato_sim's neato profile
    uses 'per_scan', below, unless ~dropouts asks for this one) that stay where the real
    ones do. The recordings miss about 70 % of the beams in runs (missing runs of
    median 8 beams, 90th percentile ~52; runs of returns of median 5, 90th
    percentile ~28), a still robot's missing beams are missing in the next scan
    too (persistence 0.99), and near surfaces give longer runs in beams than far
    ones (a wall at 0.5 m: runs of returns of median 10 beams; a room at 1.3 to
    1.7 m: 4 to 5). So the dropouts belong to the surfaces: along every wall
    segment and round every obstacle, a dark/lit pattern of alternating stretches
    with lognormal lengths in metres (MISS_RUN_*_M, HIT_RUN_*_M: the beam figures
    at the recordings' median range REFERENCE_RANGE_M), drawn once per surface
    from the laser's seed. A beam on a dark stretch has no return, on a still robot
    scan after scan and from wherever the robot looks at that stretch;
  - on top, far and grazing beams return less often (the recordings' returns have
    a median range of 1.3 m and few beyond 4 m): beyond FAR_START_M a beam is lost
    with a probability rising to FAR_DROP_MAX at range_max, and at an incidence
    whose cosine is below GRAZING_COS with GRAZING_DROP. Which beams these are is
    also a property of the surface (each stretch has a fixed uniform, its grain, held
    against the probability: a far lit stretch goes dark as a whole), so they
    persist too;
  - a dark stretch is dim: seen from nearer than its own reach (DIM_REACH_MIN_M to
    DIM_REACH_M) it returns, so near surfaces return more of their beams, and an
    obstacle hidden in a dark stretch turns up as the robot closes in; and on a
    round obstacle no dark stretch is longer than ROUND_DARK_MAX_SHARE of it;
  - scan to scan, a few beams flicker: a beam at the edge of a dark stretch flips
    with FLICKER_EDGE (the recordings' persistence is 0.99, not 1);
  - the person's legs (the moving circles) are cloth, not walls: each of their
    beams returns with LEG_RETURN_P, drawn afresh every scan (the legs move). The
    recordings' labelled person (../shared/bags/labels) gives about half of the
    beams it subtends, 0.3 to 2.5 m away: 12 to 21 returns within 0.3 m of the
    person's centre at 0.3 to 0.6 m. leg_return_p sets it per laser.
  dropouts='per_scan' is the older model: alternating runs of lognormal lengths in
  beams (MISS_RUN_*, HIT_RUN_*) drawn afresh for every scan, plus far and grazing
  losses drawn per scan, the legs' beams by LEG_RETURN_P as above; dropouts='none'
  keeps every beam that hits something in range (the course's Gazebo).
Without noise: exact ranges, every beam that hits something within range returns.

stale_repeat (default 0, off): the share of beams that repeat, exactly, what the
same beam reported in the previous scan, return or no return, as the 2017
driver re-sends readings the laser has not refreshed (STALE_REPEAT_2017: a still
robot's returns equal the previous scan's in 66 % of the recordings' beams).

A missing beam reads `no_return`: 0.0 (the robot) or inf (the course's Gazebo).
No rospy here.
"""
import math

import numpy as np

from warmup_project.geometry import compose
from warmup_project.neato import (LASER_POSE, MIN_VISIBLE_RANGE_M, NO_RETURN, SCAN_ANGLE_MIN_RAD,
                                  SCAN_BEAMS, SCAN_INCREMENT_RAD, SCAN_RANGE_MAX_M)
from warmup_project.world_geometry import NO_SURFACE

RANGE_NOISE_SIGMA_M = 0.002       # a still robot's returns scatter 1.7 mm about each beam's median
RANGE_RESOLUTION_M = 0.001
DROPOUT_MODELS = ('surface', 'per_scan', 'none')
# Lognormal run lengths in beams (the per-scan model): median and log-space sigma.
# sigma = ln(p90 / median) / z90.
Z90 = 1.2816
MISS_RUN_MEDIAN_BEAMS = 7.5
MISS_RUN_SIGMA = math.log(52.0 / 8.0) / Z90
HIT_RUN_MEDIAN_BEAMS = 5.0
HIT_RUN_SIGMA = math.log(28.0 / 5.0) / Z90
HIT_RUN_MAX_BEAMS = 45      # the recordings' runs of returns have a light tail (99th pct 45)
MISS_RUN_MAX_BEAMS = 285    # the longest missing run in a recorded scan that has returns
# The surface model: the same runs in metres of surface. One beam at the recordings' median
# returned range REFERENCE_RANGE_M covers REFERENCE_RANGE_M * SCAN_INCREMENT_RAD (2.3 cm) of a
# surface seen head on; surfaces are mostly seen at an angle, where a beam covers more of
# them, so the stretches are longer than the beam runs times that: fitted with
# tools/sim_vs_bags.py over seeds 3, 5 and 11 (dark 0.26 m and lit 0.19 m give the recordings
# median runs of 8 and 5 beams).
REFERENCE_RANGE_M = 1.3
MISS_RUN_MEDIAN_M = 0.26
MISS_RUN_SIGMA_M = MISS_RUN_SIGMA
MISS_RUN_MAX_M = 10.0       # a whole wall of a room can be dark
HIT_RUN_MEDIAN_M = 0.19
HIT_RUN_SIGMA_M = HIT_RUN_SIGMA
HIT_RUN_MAX_M = 2.0         # the recordings' light tail of returns (45 beams at 2.6 cm)
# A dark stretch is dim, not black: seen from nearer than its reach (uniform in
# [DIM_REACH_MIN_M, DIM_REACH_M), drawn once per stretch) it returns. So a close surface
# returns more of its beams (the recordings' still scenes: near things return, the room
# beyond 1.2 m does not; a wall followed at 0.46 m gives runs of returns of median 10 beams),
# and nothing stays hidden within DIM_REACH_MIN_M of the laser (0.18 m ahead of the bumper).
DIM_REACH_MIN_M = 0.45
DIM_REACH_M = 0.6
# A round obstacle's dark stretches are at most this share of its circumference: the half
# of it facing the laser always holds a lit part (round things return best where they face
# the beam head on), so no post stays invisible on a whole approach
ROUND_DARK_MAX_SHARE = 0.25
FLICKER_EDGE = 0.1          # a beam at the edge of a dark stretch flips in one scan
LEG_RETURN_P = 0.5          # a leg's beam returns (cloth, moving)
# Far beams: of the recordings' returns only 10 % lie beyond 3 m and 4 % beyond 4 m (median
# 1.3 m); losses from 2 m on, rising to FAR_DROP_MAX at range_max, give the sim's worlds that
# fall-off (tools/sim_vs_bags.py; from 3.5 m on the sim's returns had a median of 1.8 m)
FAR_START_M = 2.0
FAR_DROP_MAX = 0.9
GRAZING_COS = 0.2           # incidence beyond about 78 degrees from the normal
GRAZING_DROP = 0.7
RUNS_PER_DRAW = 64          # run lengths drawn at once; more are drawn if they fall short
STALE_REPEAT_2017 = 0.66    # the 2017 driver's share of re-sent readings on a still robot
SEED_BITS = 63              # the surface patterns' seed, drawn once from the laser's rng


class Laser(object):
    """Casts the Neato's beams. scan(world, robot_pose, legs) -> numpy (361,) ranges.

    Keyword arguments beyond the first five (all optional, the robot's by default):
      dropouts            'surface' (persistent, the default here; the simulator's neato
                          profile asks for 'per_scan'), 'per_scan' (the older model) or
                          'none' (every beam that hits something in range returns); only
                          with noise
      range_noise_sigma_m Gaussian range noise with noise on
      range_resolution_m  ranges rounded to this (0: not rounded)
      stale_repeat        share of beams that repeat the previous scan's value (0: off;
                          STALE_REPEAT_2017 as the 2017 driver)
      leg_return_p        a leg's beam returns with this probability, every scan afresh
    """

    def __init__(self, rng=None, noise=True, no_return=NO_RETURN, range_max_m=SCAN_RANGE_MAX_M,
                 min_visible_m=MIN_VISIBLE_RANGE_M, dropouts='surface',
                 range_noise_sigma_m=RANGE_NOISE_SIGMA_M, range_resolution_m=RANGE_RESOLUTION_M,
                 stale_repeat=0.0, leg_return_p=LEG_RETURN_P):
        if dropouts not in DROPOUT_MODELS:
            raise ValueError('dropouts %r: want one of %s' % (dropouts, ', '.join(DROPOUT_MODELS)))
        if not 0.0 <= stale_repeat <= 1.0:
            raise ValueError('stale_repeat %r: want a share in [0, 1]' % (stale_repeat,))
        if not 0.0 <= leg_return_p <= 1.0:
            raise ValueError('leg_return_p %r: want a probability in [0, 1]' % (leg_return_p,))
        if not range_noise_sigma_m >= 0.0 or not range_resolution_m >= 0.0:
            raise ValueError('range noise and resolution must be >= 0')
        self.rng = rng if rng is not None else np.random.default_rng()
        self.noise = bool(noise)
        self.no_return = float(no_return)
        self.range_max_m = range_max_m
        self.min_visible_m = min_visible_m
        self.dropouts = dropouts
        self.range_noise_sigma_m = float(range_noise_sigma_m)
        self.range_resolution_m = float(range_resolution_m)
        self.stale_repeat = float(stale_repeat)
        self.leg_return_p = float(leg_return_p)
        # beams 0..359 are distinct; beam 360 repeats beam 0
        self.beam_angles_rad = SCAN_ANGLE_MIN_RAD + SCAN_INCREMENT_RAD * np.arange(SCAN_BEAMS - 1)
        self._pattern_seed = int(self.rng.integers(0, 2 ** SEED_BITS))
        self._patterns = {}         # (world id, surface, length) -> SurfacePattern
        self._last = None           # the previous scan's 360 values (stale repeats)

    def true_ranges(self, world, robot_pose, legs=None):
        """(range_m, cos_incidence) of the 360 distinct beams, exact, inf where nothing is hit."""
        lx, ly, lyaw = compose(robot_pose, LASER_POSE)
        return world.cast_rays(lx, ly, lyaw + self.beam_angles_rad, legs)

    def scan(self, world, robot_pose, legs=None):
        """The 361 ranges a scan from robot_pose (world frame) reports."""
        lx, ly, lyaw = compose(robot_pose, LASER_POSE)
        ranges, cos_inc, surface, along = world.cast_rays(lx, ly, lyaw + self.beam_angles_rad,
                                                          legs, detail=True)
        seen = (ranges >= self.min_visible_m) & (ranges <= self.range_max_m)
        if self.noise:
            if self.range_noise_sigma_m > 0.0:
                ranges = ranges + self.rng.normal(0.0, self.range_noise_sigma_m,
                                                  size=ranges.shape)
            if self.range_resolution_m > 0.0:
                ranges = np.round(ranges / self.range_resolution_m) * self.range_resolution_m
            first_leg = len(world.segments) + len(world.obstacles)
            if self.dropouts == 'surface':
                seen &= ~self.surface_dropout(world, ranges, cos_inc, surface, along, first_leg)
            elif self.dropouts == 'per_scan':
                seen &= ~self.dropout(ranges, cos_inc, surface >= first_leg)
            seen &= (ranges >= self.min_visible_m) & (ranges <= self.range_max_m)
        out = np.where(seen, ranges, self.no_return)
        if self.stale_repeat > 0.0:
            if self._last is not None:
                stale = self.rng.random(len(out)) < self.stale_repeat
                out = np.where(stale, self._last, out)
            self._last = out.copy()
        return np.append(out, out[0])

    # --- the surface model ---------------------------------------------------------------------

    def surface_dropout(self, world, ranges, cos_inc, surface, along, first_leg):
        """Boolean mask of the beams that lose their return: the surfaces' dark stretches, far
        and grazing losses fixed on the surfaces, a few flickers; legs by chance."""
        n = len(ranges)
        lost = np.zeros(n, dtype=bool)
        grain = np.ones(n)      # the surface's fixed uniform where each beam lands
        far = np.clip((ranges - FAR_START_M) / (self.range_max_m - FAR_START_M), 0.0, 1.0)
        loss_p = far * FAR_DROP_MAX + np.where(cos_inc < GRAZING_COS, GRAZING_DROP, 0.0)
        static = (surface != NO_SURFACE) & (surface < first_leg)
        for sid in np.unique(surface[static]):
            beams = surface == sid
            pattern = self._pattern(world, int(sid))
            lost[beams], grain[beams] = pattern.at(along[beams], ranges[beams])
        lost |= static & (grain < loss_p)
        # flickers happen at the edges of the dark stretches (marginal returns)
        edge = (lost != np.roll(lost, 1)) | (lost != np.roll(lost, -1))
        lost ^= edge & (self.rng.random(n) < FLICKER_EDGE)
        self._lose_leg_beams(lost, surface >= first_leg)
        return lost

    def _lose_leg_beams(self, lost, legs):
        """In lost (a beam mask), the legs' beams (mask legs) drawn afresh: each is lost
        unless it returns with leg_return_p."""
        if legs.any():
            lost[legs] = self.rng.random(int(legs.sum())) >= self.leg_return_p

    def _pattern(self, world, sid):
        key = (id(world), sid)
        pattern = self._patterns.get(key)
        if pattern is None:
            length = _surface_length(world, sid)
            rng = np.random.default_rng([self._pattern_seed, sid])
            round_thing = sid >= len(world.segments)
            longest_dark = ROUND_DARK_MAX_SHARE * length if round_thing else MISS_RUN_MAX_M
            pattern = self._patterns[key] = SurfacePattern(rng, length, longest_dark)
        return pattern

    # --- the per-scan model --------------------------------------------------------------------

    def dropout(self, ranges, cos_inc, legs=None):
        """Boolean mask of the beams that lose their return: runs by chance, far, grazing;
        the beams on legs (mask legs, if given) by chance alone, as in the surface model (the
        runs, which hid a person standing 1 m away in 4 scans of 10, where the recordings'
        labelled person has no return in 1 scan of 16 at most)."""
        n = len(ranges)
        lost = self.dropout_runs(n)
        chance = self.rng.random(n)
        far = np.clip((ranges - FAR_START_M) / (self.range_max_m - FAR_START_M), 0.0, 1.0)
        lost |= chance < far * FAR_DROP_MAX
        lost |= (cos_inc < GRAZING_COS) & (chance < GRAZING_DROP)
        if legs is not None:
            self._lose_leg_beams(lost, legs)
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


class SurfacePattern(object):
    """One surface's fixed dropout pattern over [0, length_m] of it.

    at(along_m, range_m) -> (dark (bool array), grain (uniforms in [0, 1))): whether each
    point, seen from range_m, lies on a dark stretch (nearer than the stretch's reach it
    returns), and the surface's fixed uniform there (one per stretch).
    """

    def __init__(self, rng, length_m, longest_dark_m=MISS_RUN_MAX_M):
        # alternate dark and lit stretches from a random phase before the surface's start
        miss_median, hit_median = math.log(MISS_RUN_MEDIAN_M), math.log(HIT_RUN_MEDIAN_M)
        offset = rng.uniform(0.0, MISS_RUN_MEDIAN_M + HIT_RUN_MEDIAN_M)
        edges, total = [], 0.0
        while total < length_m + offset:
            miss = np.minimum(rng.lognormal(miss_median, MISS_RUN_SIGMA_M, RUNS_PER_DRAW),
                              longest_dark_m)
            hit = np.minimum(rng.lognormal(hit_median, HIT_RUN_SIGMA_M, RUNS_PER_DRAW),
                             HIT_RUN_MAX_M)
            pair = np.cumsum(np.column_stack((miss, hit)).ravel()) + total
            edges.append(pair)
            total = float(pair[-1])
        self.edges_m = np.concatenate(edges) - offset       # stretch k ends at edges_m[k]
        self.grain = rng.random(len(self.edges_m) + 1)
        self.reach_m = DIM_REACH_MIN_M + rng.random(len(self.edges_m) + 1) * (
            DIM_REACH_M - DIM_REACH_MIN_M)

    def at(self, along_m, range_m):
        k = np.searchsorted(self.edges_m, along_m, side='right')
        dark = (k % 2 == 0) & (range_m >= self.reach_m[k])      # even stretches are dark
        return dark, self.grain[k]


def _surface_length(world, sid):
    """Length (m) of surface sid of world: a segment's length or an obstacle's circumference."""
    m = len(world.segments)
    if sid < m:
        x1, y1, x2, y2 = world.segments[sid]
        return math.hypot(x2 - x1, y2 - y1)
    return 2.0 * math.pi * float(world.obstacles[sid - m][2])
