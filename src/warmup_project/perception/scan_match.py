"""ScanMatcher: odometry corrected by matching each scan to the local grid built so far.

Pure numpy, no rospy. Poses are (x, y, yaw); metres, radians.

Wheel odometry drifts: a scale error of half a percent and a fifth of a degree of heading a
metre put a robot 0.1 to 0.2 m off after a detour of 15 m. The grid (perception.occupancy)
remembers where the walls and obstacles were seen while the odometry was still good, so a
later scan, laid over it from where odometry says the robot is, lands beside them by the drift.
The matcher moves the scan to fit:

    matcher = ScanMatcher()
    correction = (0.0, 0.0, 0.0)                  # map <- odom, identity at the start
    pose_map = compose(correction, pose_odom)
    pose_map = matcher.refine(grid.distance_to_occupied(), grid.world_to_cell,
                              grid.resolution_m, pose_map, points_base)
    correction = compose(pose_map, inverse(pose_odom))

`refine` scores a pose by the mean squared distance (capped at cap_m) from the scan's points to
the grid's occupied cells, read off the grid's distance field between cell centres (bilinear).
The points near the map (within cap_m at the pose given: the others are new things, or
clutter) are moved by step_m and step_rad along x, y and yaw, each way; a parabola through the
three scores of an axis gives that axis's best offset (within one step), and a fraction (gain)
of it is taken. An axis with no clear minimum (a long wall says nothing of the way along it) is
left alone, and so is a scan with fewer than min_points near the map. One small step a scan:
the drift is slow (under a millimetre a scan at the Neato's speed), and a bad scan moves little.
The field is 0 at the centres of the cells the map's returns fell in, so a match is good to
about half a cell (0.025 m): it pulls a wall's points onto those centres. That error is bounded,
where odometry's grows with the distance driven.
"""
import numpy as np

from warmup_project.geometry import finite_points, to_parent_array

STEP_M = 0.01               # the probe step along x and y
STEP_RAD = 0.004            # ... and in yaw (0.23 deg)
CAP_M = 0.1                 # a point farther than this from the map is not matched
MIN_POINTS = 20             # fewer points near the map: no correction
GAIN = 0.5                  # the fraction of the parabola's offset taken at a scan
MIN_CURVATURE = 1e-6        # an axis whose scores bend less (m^2 over a step) is unobserved


class ScanMatcher(object):
    """refine(distance_m, to_cell, resolution_m, pose, points_base) -> the pose that fits."""

    def __init__(self, step_m=STEP_M, step_rad=STEP_RAD, cap_m=CAP_M, min_points=MIN_POINTS,
                 gain=GAIN):
        self.step_m, self.step_rad = step_m, step_rad
        self.cap_m, self.min_points, self.gain = cap_m, min_points, gain
        self.matched = 0            # points near the map at the last refine

    def refine(self, distance_m, to_cell, resolution_m, pose, points_base):
        pose = np.asarray(pose, dtype=float)
        pts = finite_points(points_base)
        self.matched = 0
        if not len(pts) or not np.all(np.isfinite(pose)) or not np.isfinite(distance_m).any():
            return pose                 # nothing to match, or nothing in the map yet
        field = _Field(distance_m, to_cell, resolution_m)
        world = to_parent_array(pose, pts)
        near = field.at(world) < self.cap_m
        self.matched = int(near.sum())
        if self.matched < self.min_points:
            return pose
        pts = pts[near]

        def score(p):
            return float(np.mean(np.minimum(field.at(to_parent_array(p, pts)), self.cap_m) ** 2))

        centre = score(pose)
        offset = np.zeros(3)
        for axis, step in enumerate((self.step_m, self.step_m, self.step_rad)):
            probe = np.zeros(3)
            probe[axis] = step
            lo, hi = score(pose - probe), score(pose + probe)
            bend = lo + hi - 2.0 * centre
            if bend > MIN_CURVATURE:
                offset[axis] = step * float(np.clip(0.5 * (lo - hi) / bend, -1.0, 1.0))
        return pose + self.gain * offset


class _Field(object):
    """The distance field read between cell centres (bilinear); inf off the window."""

    def __init__(self, distance_m, to_cell, resolution_m):
        self.d = distance_m
        self.to_cell, self.res = to_cell, resolution_m
        self.origin = to_cell(np.zeros(2))          # the cell holding odom's origin

    def at(self, xy):
        n0, n1 = self.d.shape
        # fractional cell coordinates, 0 at the centre of the cell holding the origin
        f = xy / self.res - 0.5 + self.origin
        i0 = np.floor(f).astype(int)
        t = f - i0
        ok = (i0[:, 0] >= 0) & (i0[:, 1] >= 0) & (i0[:, 0] < n0 - 1) & (i0[:, 1] < n1 - 1)
        out = np.full(len(xy), np.inf)
        if ok.any():
            i, j = i0[ok, 0], i0[ok, 1]
            tx, ty = t[ok, 0], t[ok, 1]
            d = self.d
            out[ok] = ((1 - tx) * (1 - ty) * d[i, j] + tx * (1 - ty) * d[i + 1, j] +
                       (1 - tx) * ty * d[i, j + 1] + tx * ty * d[i + 1, j + 1])
        return out
