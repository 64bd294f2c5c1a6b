"""Scan points seen from an earlier pose, as the robot sees them now; a memory of recent scans.

Pure numpy, no rospy. Poses are (x, y, yaw) in odom; points are (N, 2) in base_link.

    now_xy = reframe_points(scan_xy, seen_from, now_at)   # one scan, from where it was taken
    memory = ScanMemory(window_s=1.0)
    memory.add(scan_time_s, seen_from, scan_xy)            # once per scan; a repeat is ignored
    xy = memory.points(now_s, now_at)                      # the last second of scans, from now

scan_time_s and now_s are on one clock (the controllers pass a scan's arrival time and the
time now). The newest scan is always kept, however old: whether it is too old to drive on
is the controller's stale_s to judge, not the memory's.

Why: the controllers run at 10 Hz and the Neato's laser at 5 Hz, so each scan is used
twice, the second time from a pose 0.02 m and a few degrees on; and one scan returns only
a fifth to a half of the beams, in runs, so it may miss a wall or an obstacle beside the
robot that the scan before saw. Odometry is good to a few millimetres over a second, so a
second of scans moved by odometry into the current base_link fills those holes, and the
wall fit or the potential field changes smoothly from one scan to the next.
"""

import numpy as np

from warmup_project.geometry import finite_points, to_local_array, to_parent_array

MEMORY_S = 1.0                 # scans remembered for this long (about 5 Neato scans)
MEMORY_SCANS = 8               # and at most this many


def to_odom(points_xy, pose):
    """Points in base_link at pose, in odom (the non-finite ones dropped)."""
    return to_parent_array(pose, finite_points(points_xy))


def from_odom(points_xy, pose):
    """Points in odom, in base_link at pose."""
    return to_local_array(pose, points_xy)


def reframe_points(xy, seen_from, now_at):
    """Points seen in base_link at pose seen_from, as seen from pose now_at."""
    return from_odom(to_odom(xy, seen_from), now_at)


class ScanMemory(object):
    """The points of the last window_s of scans, kept in odom, seen from the robot now."""

    def __init__(self, window_s=MEMORY_S, max_scans=MEMORY_SCANS):
        self.window_s = window_s
        self.max_scans = max_scans
        self.reset()

    def reset(self):
        self.scans = []          # (stamp_s, (N, 2) points in odom), oldest first

    def add(self, stamp_s, pose, points_xy):
        """Remember one scan's points (base_link at pose = (x, y, yaw) in odom). The same scan
        (the stamp of the last one added) again is ignored, so a controller may call this on
        every step with its latest scan."""
        if self.scans and stamp_s == self.scans[-1][0]:
            return
        if self.scans and stamp_s < self.scans[-1][0]:
            self.scans = []                      # time went backwards (a sim reset)
        self.scans.append((stamp_s, to_odom(points_xy, pose)))
        self.scans = self.scans[-self.max_scans:]

    def points(self, now_s, pose):
        """The points of the scans no older than window_s, and always of the newest one, in
        the frame of pose; (N, 2)."""
        self.scans = [(t, p) for t, p in self.scans if now_s - t <= self.window_s] or \
            self.scans[-1:]
        if not self.scans:
            return np.zeros((0, 2))
        return from_odom(np.vstack([p for _, p in self.scans]), pose)
