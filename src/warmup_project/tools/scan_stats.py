"""Statistics of Neato scans, the same code for the recordings and for the simulator.

Pure numpy, no rospy: every function takes plain arrays of ranges (the LaserScan's
`ranges`, 361 values with ranges[360] repeating ranges[0]) and the header's angles.

    missing = missing_mask(ranges)             # (360,) True where a beam has no return
    runs = circular_runs(missing)              # lengths of the runs of missing beams
    run_summary(runs)                          # RunSummary(median, p90, longest)
    flat_wall_residuals_m(ranges, angle_min_rad, angle_increment_rad)
                                               # RMS of local line fits, one per window
    static_noise(scans)                        # NoiseSummary of a still robot's repeated scans
    missing_persistence(scans)                 # P(missing in the next scan | missing now)

Definitions (why each is measured the way it is):
  - a beam is missing when its range is not a positive finite number (0.0 is the
    robot's "no return", inf the course Gazebo's); the recordings' values are counted as
    they are, with no range window of ours on top;
  - runs are taken round the circle (beam 359 is next to beam 0);
  - flat-wall residual: a window of WINDOW_BEAMS consecutive beams that all hold a
    return within FIT_MAX_RANGE_M is fitted by a total least squares line; the window's
    RMS perpendicular residual (corrected for the two fitted parameters) measures range
    noise where the window lies on something flat. Windows over a corner, a leg or a
    chair give large values; the median over many windows is set by the flat ones;
  - static noise: a still robot's scans of a still room, beam by beam, against that
    beam's median over the recording; a return equal to the same beam's previous return
    (to the millimetre) is a stale repeat (the 2017 driver re-sends readings the laser
    has not refreshed) and is counted, not used; deviations beyond NOISE_TRIM_M (a
    person or a chair moving through the beam) are left out.
"""
import math
from collections import namedtuple

import numpy as np

from warmup_project.neato import SCAN_ANGLE_MIN_RAD, SCAN_BEAMS, SCAN_INCREMENT_RAD

DISTINCT_BEAMS = SCAN_BEAMS - 1     # ranges[360] repeats ranges[0]
WINDOW_BEAMS = 7                    # consecutive returns in one local line fit
FIT_MAX_RANGE_M = 3.0               # farther returns are too sparse and too noisy to fit
LINE_DOF = 2                        # a line has two parameters
NOISE_TRIM_M = 0.02                 # deviations beyond this are moving things, not noise
STALE_TOLERANCE_M = 0.0005          # half the driver's 1 mm resolution
MIN_RETURNS_PER_BEAM = 10           # a beam with fewer returns has no usable median
# the recordings where the robot stands still (NEATO.md, bags/README.md): one pose each,
# scanned 220-240 times, so they are left out of pools of scans from many poses
STILL_RECORDINGS = ('static_robot_chair_2017-01-30', 'person_walk_static_robot_2017-01-30')
PERCENTILE_90 = 90.0
PERCENTILE_99 = 99.0

RunSummary = namedtuple('RunSummary', 'median p90 p99 longest count')
NoiseSummary = namedtuple('NoiseSummary', 'sigma_m stale_fraction samples')


def missing_mask(ranges, beams=DISTINCT_BEAMS):
    """(beams,) bool: True where the beam holds no return (not a positive finite number)."""
    r = np.asarray(ranges, dtype=float).ravel()[:beams]
    with np.errstate(invalid='ignore'):
        return ~(np.isfinite(r) & (r > 0.0))


def circular_runs(flags):
    """Lengths of the runs of True in a circular boolean array (list of ints)."""
    flags = np.asarray(flags, dtype=bool)
    if flags.all():
        return [len(flags)]
    if not flags.any():
        return []
    rolled = np.roll(flags, -int(np.argmin(flags)))      # start on a False
    edges = np.diff(np.concatenate(([0], rolled.astype(int), [0])))
    return list(np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1))


def run_summary(runs):
    """RunSummary of run lengths; NaN figures for no runs."""
    if not len(runs):
        return RunSummary(math.nan, math.nan, math.nan, 0, 0)
    runs = np.asarray(runs, dtype=float)
    return RunSummary(float(np.median(runs)), float(np.percentile(runs, PERCENTILE_90)),
                      float(np.percentile(runs, PERCENTILE_99)), int(runs.max()), int(len(runs)))


def return_fractions(scans):
    """(S,) share of the distinct beams holding a return, one per scan."""
    return np.array([1.0 - missing_mask(r).mean() for r in scans])


def blind_scans(scans):
    """How many scans hold no return at all."""
    return int(sum(missing_mask(r).all() for r in scans))


def missing_and_hit_runs(scans):
    """(runs of missing beams, runs of returns) pooled over the scans that hold a return.

    A blind scan (no return at all: the laser starting up, or nothing within range) is
    one run of 360 that says nothing about the pattern of dropouts; blind_scans counts them.
    """
    miss, hit = [], []
    for r in scans:
        m = missing_mask(r)
        if m.all():
            continue
        miss += circular_runs(m)
        hit += circular_runs(~m)
    return miss, hit


def returned_ranges(scans):
    """All returned ranges, pooled (1-D array, m)."""
    out = [np.asarray(r, dtype=float).ravel()[:DISTINCT_BEAMS][~missing_mask(r)] for r in scans]
    return np.concatenate(out) if out else np.zeros(0)


def nearest_returns(scans):
    """(S',) the nearest return of each scan that has one, m."""
    out = []
    for r in scans:
        m = missing_mask(r)
        if not m.all():
            out.append(float(np.asarray(r, dtype=float).ravel()[:DISTINCT_BEAMS][~m].min()))
    return np.array(out)


def laser_points(ranges, angle_min_rad=SCAN_ANGLE_MIN_RAD,
                 angle_increment_rad=SCAN_INCREMENT_RAD):
    """(360, 2) the beams' end points in the laser's own frame (NaN where missing).

    Only shapes are measured here (residuals of line fits), which do not depend on the
    frame, so the laser frame of the header's angles is enough.
    """
    r = np.asarray(ranges, dtype=float).ravel()[:DISTINCT_BEAMS]
    a = angle_min_rad + angle_increment_rad * np.arange(len(r))
    r = np.where(missing_mask(r, len(r)), np.nan, r)
    return np.column_stack((r * np.cos(a), r * np.sin(a)))


def window_residual_m(xy):
    """RMS perpendicular residual of a total least squares line through the points."""
    d = xy - xy.mean(axis=0)
    smallest = np.linalg.eigvalsh(d.T.dot(d))[0]
    return math.sqrt(max(smallest, 0.0) / (len(xy) - LINE_DOF))


def flat_wall_residuals_m(ranges, angle_min_rad=SCAN_ANGLE_MIN_RAD,
                          angle_increment_rad=SCAN_INCREMENT_RAD, window=WINDOW_BEAMS,
                          max_range_m=FIT_MAX_RANGE_M):
    """One RMS line-fit residual per window of `window` consecutive returns (list, m).

    Windows do not overlap (each beam counts once) and do not wrap round the circle.
    """
    xy = laser_points(ranges, angle_min_rad, angle_increment_rad)
    r = np.hypot(xy[:, 0], xy[:, 1])
    usable = np.isfinite(r) & (r <= max_range_m)
    out = []
    i = 0
    n = len(r)
    while i + window <= n:
        if usable[i:i + window].all():
            out.append(window_residual_m(xy[i:i + window]))
            i += window
        else:
            # jump past the last unusable beam of this window
            i += int(np.flatnonzero(~usable[i:i + window])[-1]) + 1
    return out


def static_noise(scans, trim_m=NOISE_TRIM_M):
    """NoiseSummary of a still robot's scans (S, >=360): per-scan range noise, stale share.

    sigma_m: the standard deviation of the fresh returns about their beam's median
    (within trim_m of it); stale_fraction: the share of returns equal to the same beam's
    return in the previous scan.
    """
    r = np.asarray([np.asarray(s, dtype=float).ravel()[:DISTINCT_BEAMS] for s in scans])
    if r.ndim != 2 or len(r) < 2:
        return NoiseSummary(math.nan, math.nan, 0)
    present = ~np.array([missing_mask(s) for s in r])
    stale = np.zeros_like(present)
    stale[1:] = present[1:] & present[:-1] & (np.abs(r[1:] - r[:-1]) <= STALE_TOLERANCE_M)
    fresh = present & ~stale
    deviations = []
    for beam in range(r.shape[1]):
        values = r[fresh[:, beam], beam]
        if len(values) < MIN_RETURNS_PER_BEAM:
            continue
        dev = values - np.median(values)
        deviations.append(dev[np.abs(dev) <= trim_m])
    if not deviations:
        return NoiseSummary(math.nan, float(stale.sum()) / max(int(present.sum()), 1), 0)
    dev = np.concatenate(deviations)
    return NoiseSummary(float(np.sqrt(np.mean(dev * dev))) if len(dev) else math.nan,
                        float(stale.sum()) / max(int(present.sum()), 1), int(len(dev)))


def missing_persistence(scans):
    """The share of missing beams that are missing in the next scan too (NaN if none).

    On a still robot this says whether the laser's dropouts stay put from scan to scan (a
    dark surface, a stale reading) or are drawn afresh; it equals the missing share
    itself when every scan's dropouts are independent of the last.
    """
    masks = np.array([missing_mask(s) for s in scans])
    if len(masks) < 2:
        return math.nan
    before = masks[:-1]
    if not before.any():
        return math.nan
    return float((before & masks[1:]).sum()) / float(before.sum())
