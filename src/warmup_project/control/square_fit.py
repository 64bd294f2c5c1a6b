"""Where a square fits: of the four squares with a corner where the robot stands, the one to drive.

Pure numpy, no rospy. Points in base_link (x forward, y left), metres, radians.

The state machine starts its square wherever the bump happened: mostly with the person who
was followed just ahead (the evaluator's state-machine scenes: the square driven as
configured, its first side straight at them, was given up, blocked, in more than half of
its cycles), or beside a wall. A square with its first corner at the robot, its turns the
configured way, lies in one of four quadrants around it, by the heading of its first side:
straight on (offset 0, the configured square), or turned a quarter, or a half turn, first.

    offset_rad = fit_offset(points_xy, side_m, sides, turn_sign, body_radius_m)

Each candidate's sides are swept by the body's disc plus margin_m; the points (a second or
so of scans, perception.scan_memory) in that band count against it, but those within the
band's half-width of the start: they are in every band (what the bump touched: the person,
a wall), and tell none apart. What touched the front counts against the squares whose first
side (or last) runs into it, so the square leads away from it. The first candidate, in the
order of OFFSET_ORDER (straight on, the quarter turn whose
square still lies ahead, the other quarter, the half turn), with no point in its band is
chosen; with none free, the one with the fewest points (the first of equals): the square is
driven where it is least in the way, and still pauses for what it meets (DriveSquare).
"""
import math

import numpy as np

from warmup_project.control.clearance import DEFAULT_SWEEP_MARGIN_M
from warmup_project.control.square import plan_polygon
from warmup_project.geometry import finite_points

MARGIN_M = DEFAULT_SWEEP_MARGIN_M  # the band: the body's radius plus DriveSquare's sweep margin
# the offsets tried, in turns of the configured direction: straight on, then a quarter turn
# the other way (its square lies ahead, on the other side), a quarter turn this way (behind),
# a half turn
OFFSET_ORDER = (0.0, -0.5 * math.pi, 0.5 * math.pi, math.pi)


def polygon(side_m, sides, turn_sign, offset_rad):
    """The corners (sides + 1, the first and last at the origin) of the polygon whose first
    side heads offset_rad (control.square.plan_polygon from the origin), as an array."""
    return np.array(plan_polygon((0.0, 0.0, offset_rad), side_m, sides, turn_sign)[0])


def points_in_band(points_xy, corners, half_width_m):
    """How many of the points lie within half_width_m of the polyline through corners."""
    pts = np.asarray(points_xy, dtype=float).reshape(-1, 2)
    if not len(pts):
        return 0
    near = np.zeros(len(pts), dtype=bool)
    for a, b in zip(corners[:-1], corners[1:]):
        ab = b - a
        length2 = float(np.dot(ab, ab))
        u = np.clip(((pts - a) @ ab) / length2, 0.0, 1.0) if length2 > 0.0 else \
            np.zeros(len(pts))
        d = pts - (a + u[:, None] * ab)
        near |= np.einsum('ij,ij->i', d, d) <= half_width_m ** 2
    return int(np.sum(near))


def fit_offset(points_xy, side_m, sides, turn_sign, body_radius_m, margin_m=MARGIN_M):
    """The heading of the first side, relative to the robot's, of the square to drive
    (0.0: the configured one). points_xy: (N, 2) in base_link; non-finite ones are left
    out; with none, 0.0."""
    pts = finite_points(np.asarray(points_xy, dtype=float).reshape(-1, 2))
    pts = pts[np.hypot(pts[:, 0], pts[:, 1]) > body_radius_m + margin_m]
    best = None
    for offset in OFFSET_ORDER:
        offset = turn_sign * offset if offset != math.pi else offset
        count = points_in_band(pts, polygon(side_m, sides, turn_sign, offset),
                               body_radius_m + margin_m)
        if count == 0:
            return offset
        if best is None or count < best[0]:
            best = (count, offset)
    return best[1]
