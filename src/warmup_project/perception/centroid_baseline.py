"""The 2017 project's person follower: the centre of mass of a front window's points. Pure.

Anything in the window (a wall, a chair) pulls it; it is kept as the baseline the tracker
(perception.person_tracker) is measured against, with the same face:

    est = CentroidBaseline()
    person = est.update(scan_xy, time_s, odom_pose)   # -> PersonEstimate (CENTROID) or None
"""
import math

import numpy as np

from warmup_project.geometry import finite_points
from warmup_project.perception.legs import CENTROID, MIN_RANGE_M, PersonEstimate


def in_window(xy, half_width_rad, max_range_m, min_range_m=MIN_RANGE_M, centre_rad=0.0):
    """A mask of the points within +-half_width of centre_rad and within [min, max] range."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    r = np.hypot(xy[:, 0], xy[:, 1])
    b = np.arctan2(xy[:, 1], xy[:, 0]) - centre_rad
    b = (b + math.pi) % (2.0 * math.pi) - math.pi
    return (np.abs(b) <= half_width_rad) & (r <= max_range_m) & (r >= min_range_m)


def window_centroid(xy, half_width_rad, max_range_m, min_range_m=MIN_RANGE_M):
    """The original's person: the centre of mass (x, y) of the points in the front window,
    or None when the window is empty."""
    xy = finite_points(xy)
    sel = xy[in_window(xy, half_width_rad, max_range_m, min_range_m)]
    if len(sel) == 0:
        return None
    c = sel.mean(axis=0)
    return float(c[0]), float(c[1])


class CentroidBaseline(object):
    """The original's person follower: the centre of mass of the points in a front window.

    update(scan_xy, time_s=None, odom_pose=None) -> PersonEstimate (kind CENTROID) or None.
    """

    def __init__(self, window_bearing_rad=math.radians(45.0), window_range_m=2.0,
                 min_range_m=MIN_RANGE_M):
        self.window_bearing_rad = window_bearing_rad
        self.window_range_m = window_range_m
        self.min_range_m = min_range_m
        self.estimate = None

    def reset(self):
        self.estimate = None

    def update(self, scan_xy, time_s=None, odom_pose=None):
        c = window_centroid(scan_xy, self.window_bearing_rad, self.window_range_m,
                            self.min_range_m)
        self.estimate = None if c is None else PersonEstimate(c[0], c[1], 0.0, 0.0, True,
                                                              0.0, CENTROID)
        return self.estimate

    def predict(self, time_s=None, odom_pose=None):
        """The latest estimate, as it was: the original had no memory of the person."""
        return self.estimate
