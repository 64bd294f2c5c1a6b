"""What stays put: a short memory of the last scans, registered by odometry. Pure, numpy.

A person moves, or has moved; a wall end, a table leg or a chair stays where it is in odom
for seconds. StaticBackground keeps the last MEMORY_S of scans as ranges by bearing from
where the laser was (in odom), and judges each point of a new scan against them:

  - *seen there before* (static): scans at least STATIC_AGE_S old had a return at the same
    place (within OCCUPIED_MARGIN_M of the range, on a beam within the registration error
    REGISTRATION_RAD + REGISTRATION_M of the bearing from their laser), at least
    STATIC_MIN_SCANS of them, and no scan saw through it;
  - *seen through* (moving): FREE_MIN_SCANS scans of the memory had a return more than
    FREE_MARGIN_M beyond the point on its bearing, and no return short of that on the
    beams within the registration error: the place was empty then. A missing beam (0.0)
    says nothing.

Points that belong to the person being tracked can be left out of the memory (add's
exclude mask), so that a person who stops does not turn into background while followed.

    memory = StaticBackground()
    static, moving = memory.evidence(time_s, points_odom)  # bool arrays, before add()
    memory.add(time_s, laser_xy_odom, points_odom, exclude=person_points)
"""
import math

import numpy as np

MEMORY_S = 3.0               # scans kept this long: a few of a person's steps, and long
                             # enough to see furniture stay put while the robot drives
STATIC_AGE_S = 1.0           # a return is background when scans this old saw it too (a
                             # walking person has moved a leg's width well within this)...
STATIC_MIN_SCANS = 2         # ...in at least this many of them
BIN_RAD = math.pi / 180.0    # the Neato's beam spacing: one range kept per degree
BINS = int(round(2.0 * math.pi / BIN_RAD))
FREE_MARGIN_M = 0.15         # a return this far beyond a point on its beam saw through it
                             # (more than a leg's depth plus range noise and odometry drift)
OCCUPIED_MARGIN_M = 0.06     # a return this near a point's range on its beam was at it
REGISTRATION_RAD = math.radians(2.0)  # how far a scan's bearings may be off the odometry's
                             # (plus blur_rad, when a caller knows the sweep was smeared)...
REGISTRATION_M = 0.04        # ...and its position (odometry at 7 to 20 Hz, 0.3 m/s)
MAX_SIDE_BINS = 16           # the beams beside a point looked at, at most
FREE_MIN_SCANS = 2           # a point is moving when at least this many scans saw through it
MIN_AGE_S = 1e-3             # a scan is judged against scans older than itself only


class StaticBackground(object):
    def __init__(self, memory_s=MEMORY_S, static_age_s=STATIC_AGE_S,
                 static_min_scans=STATIC_MIN_SCANS):
        self.memory_s, self.static_age_s = memory_s, static_age_s
        self.static_min_scans = static_min_scans
        self.reset()

    def reset(self):
        self.times = []              # per scan kept: time (s)
        self.origins = []            # laser position in odom (x, y)
        self.ranges = []             # (BINS,) range by odom bearing from the laser, 0 = none
        self.blurs = []              # how much the robot turned in the sweep (rad)
        self.last_pts = None         # the points of the last scan added

    def __len__(self):
        return len(self.times)

    @staticmethod
    def _polar(origin, pts):
        d = pts - np.asarray(origin, dtype=float)[None, :]
        r = np.hypot(d[:, 0], d[:, 1])
        b = np.round(np.arctan2(d[:, 1], d[:, 0]) / BIN_RAD).astype(int) % BINS
        return r, b

    def add(self, time_s, laser_xy, pts_odom, exclude=None, blur_rad=0.0):
        """Remember a scan: its points in odom, seen from the laser at laser_xy (odom); the
        beams of points where exclude is true are kept as 'no return'. blur_rad: how much the
        robot turned during the sweep (its bearings are that uncertain)."""
        if self.times and time_s < self.times[-1]:
            self.reset()             # time went backwards: another timeline
        pts = np.asarray(pts_odom, dtype=float).reshape(-1, 2)
        if self.last_pts is not None and self.last_pts.shape == pts.shape and \
                np.array_equal(self.last_pts, pts):
            return                   # the same sweep again (some recordings repeat scans):
                                     # it is no second look at the scene
        self.last_pts = pts
        ranges = np.full(BINS, np.inf)
        if len(pts):
            r, b = self._polar(laser_xy, pts)
            np.minimum.at(ranges, b, r)
            if exclude is not None and np.any(exclude):
                ranges[b[np.asarray(exclude, dtype=bool)]] = np.inf
        ranges[~np.isfinite(ranges)] = 0.0
        self.times.append(float(time_s))
        self.origins.append((float(laser_xy[0]), float(laser_xy[1])))
        self.ranges.append(ranges)
        self.blurs.append(float(blur_rad))
        keep = next((i for i, t in enumerate(self.times) if time_s - t <= self.memory_s),
                    len(self.times))
        del self.times[:keep], self.origins[:keep], self.ranges[:keep], self.blurs[:keep]

    def evidence(self, time_s, pts_odom, blur_rad=0.0):
        """(static, moving): bool arrays over pts_odom (odom points of a scan at time_s, in
        whose sweep the robot turned blur_rad)."""
        pts = np.asarray(pts_odom, dtype=float).reshape(-1, 2)
        n = len(pts)
        old = [k for k, t in enumerate(self.times) if t < time_s - MIN_AGE_S]
        if n == 0 or not old:
            return np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        origins = np.asarray([self.origins[k] for k in old])            # (K, 2)
        ranges = np.asarray([self.ranges[k] for k in old])              # (K, BINS)
        d = pts[None, :, :] - origins[:, None, :]                        # (K, N, 2)
        r = np.hypot(d[..., 0], d[..., 1])
        b = np.round(np.arctan2(d[..., 1], d[..., 0]) / BIN_RAD).astype(int) % BINS
        centre = ranges[np.arange(len(old))[:, None], b]
        # the beams beside, as far as the registration may be off at this range
        blur = np.asarray([self.blurs[k] for k in old])[:, None] + blur_rad
        reach = np.minimum(MAX_SIDE_BINS, np.ceil(
            (REGISTRATION_RAD + blur + np.arctan2(REGISTRATION_M, np.maximum(r, 1e-6)))
            / BIN_RAD))
        aged = (np.asarray([self.times[k] for k in old]) <= time_s - self.static_age_s)
        # at the point on its own beam: the beams beside need not be looked at
        near = (centre > 0.0) & (np.abs(centre - r) <= OCCUPIED_MARGIN_M)
        # the rest of (scan, point) pairs, on the beams beside as well: an aged scan's that
        # was not at the point on its own beam (for near), and every scan's whose own beam
        # went well beyond it (for through; a beam short of that did not see through)
        k, i = np.nonzero(aged[:, None] & ~near)
        if len(k):
            side, beside, at = self._beside(ranges, b, r, reach, k, i)
            near[k, i] = np.any(beside & (np.abs(side - at) <= OCCUPIED_MARGIN_M), axis=1)
        through = centre > r + FREE_MARGIN_M
        k, i = np.nonzero(through)
        if len(k):
            # seen through: every return on the beams around went well beyond the point (a
            # beam grazing a wall, or passing an edge, has neighbours that do not)
            side, beside, at = self._beside(ranges, b, r, reach, k, i)
            through[k, i] = ~np.any(beside & (side <= at + FREE_MARGIN_M), axis=1)
        seen = np.sum(near & aged[:, None], axis=0)
        free = np.sum(through, axis=0)
        return (seen >= self.static_min_scans) & (free == 0), free >= FREE_MIN_SCANS

    @staticmethod
    def _beside(ranges, b, r, reach, k, i):
        """For the (scan k, point i) pairs: the ranges of scan k on the beams around point
        i's, (M, 2W+1); which of them count (within its reach, with a return); the point's
        range from scan k's laser, (M, 1). Every beam beside at once: a loop over them
        costs numpy's calls."""
        reach = reach[k, i][:, None]
        width = int(np.max(reach))
        offsets = np.arange(-width, width + 1)[None, :]
        side = ranges[k[:, None], (b[k, i][:, None] + offsets) % BINS]
        return side, (np.abs(offsets) <= reach) & (side > 0.0), r[k, i][:, None]
