"""A world's static geometry and the questions asked of it: ray casts and nearest surfaces.

World holds the wall segments and round obstacles of a world (world.py reads them from
YAML and checks them) with its robot start, person and furniture, and answers the
geometric questions the simulator and the scorer ask: where does a ray first hit
something (many rays at once, vectorised), how far is a point from the nearest wall or
obstacle surface, and which point of each is nearest.

No rospy here. Units: m, rad; everything is in the world frame.
"""
import math

import numpy as np

from warmup_project.geometry import Pose2D

# Below this a ray is taken as parallel to a segment
PARALLEL_EPS = 1e-12
NO_SURFACE = -1         # cast_rays(detail=True)'s surface of a ray that hits nothing


class World(object):
    """The static geometry of a world, plus its robot start and person config.

    Attributes:
      name         the world's name (file name without .yaml)
      source       the file it came from (or '<memory>')
      segments     numpy (M, 4): x1, y1, x2, y2 of every wall segment, m
      obstacles    numpy (K, 3): x, y, r of every round obstacle, m
      robot_start  geometry.Pose2D of the robot's start in the world frame
      person       world.PersonConfig or None
      others       tuple of world.PersonConfig: other walkers (distractors), not to follow
      furniture    list of world.Furniture (their legs are in obstacles too)
    """

    def __init__(self, segments=(), obstacles=(), robot_start=Pose2D(0.0, 0.0, 0.0),
                 person=None, name='world', source='<memory>', furniture=(), others=()):
        self.furniture = list(furniture)
        self.others = tuple(others)
        legs = [f.legs for f in self.furniture]
        obstacles = np.vstack([np.asarray(obstacles, dtype=float).reshape(-1, 3)] + legs)
        self.name = name
        self.source = source
        self.segments = np.asarray(segments, dtype=float).reshape(-1, 4)
        self.obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 3)
        self.robot_start = Pose2D(*robot_start)
        self.person = person
        # Precomputed segment directions, so that each query does only the per-ray part
        self._seg_start = self.segments[:, 0:2]
        self._seg_vec = self.segments[:, 2:4] - self.segments[:, 0:2]
        self._seg_len2 = np.maximum(np.einsum('ij,ij->i', self._seg_vec, self._seg_vec),
                                    PARALLEL_EPS)

    # --- rays --------------------------------------------------------------------------

    def cast_rays(self, origin_x, origin_y, angles_rad, extra_circles=None, detail=False):
        """First hit of each ray from (origin_x, origin_y) at the given world angles.

        extra_circles: optional (J, 3) x, y, r of moving round things (the person's legs).
        Returns (range_m, cos_incidence): numpy arrays of len(angles_rad); range is inf
        where the ray hits nothing; cos_incidence is |cos| of the angle between the ray
        and the surface normal at the hit (1 = head on, 0 = grazing), 0 where no hit.
        With detail=True also (surface, along_m): which surface each ray hit (the M
        segments are 0..M-1, the K obstacles M..M+K-1, the extra circles M+K..; -1 where
        nothing is hit) and where on it: the distance from the segment's start, or the arc
        length round the circle from its +x point counter-clockwise, m.
        """
        angles = np.asarray(angles_rad, dtype=float)
        dx, dy = np.cos(angles), np.sin(angles)
        best = np.full(angles.shape, np.inf)
        cos_inc = np.zeros(angles.shape)
        surface = np.full(angles.shape, NO_SURFACE, dtype=int) if detail else None
        along = np.zeros(angles.shape) if detail else None
        if len(self.segments):
            self._rays_vs_segments(origin_x, origin_y, dx, dy, best, cos_inc, surface, along)
        circles = self.obstacles
        if extra_circles is not None and len(extra_circles):
            circles = np.vstack((circles, np.asarray(extra_circles, dtype=float).reshape(-1, 3)))
        if len(circles):
            _rays_vs_circles(origin_x, origin_y, dx, dy, circles, best, cos_inc, surface, along,
                             len(self.segments))
        if detail:
            return best, cos_inc, surface, along
        return best, cos_inc

    def _rays_vs_segments(self, ox, oy, dx, dy, best, cos_inc, surface=None, along=None):
        """Ray o + s*d against segment p + u*e: s = cross(p-o, e)/cross(d, e),
        u = cross(p-o, d)/cross(d, e), a hit when s > 0 and 0 <= u <= 1."""
        ex, ey = self._seg_vec[:, 0], self._seg_vec[:, 1]
        wx, wy = self._seg_start[:, 0] - ox, self._seg_start[:, 1] - oy
        denom = dx[:, None] * ey[None, :] - dy[:, None] * ex[None, :]          # (N, M)
        parallel = np.abs(denom) < PARALLEL_EPS
        denom = np.where(parallel, 1.0, denom)
        s = (wx * ey - wy * ex)[None, :] / denom
        u = (wx[None, :] * dy[:, None] - wy[None, :] * dx[:, None]) / denom
        hit = ~parallel & (s > 0.0) & (u >= 0.0) & (u <= 1.0)
        s = np.where(hit, s, np.inf)
        j = np.argmin(s, axis=1)
        rows = np.arange(len(dx))
        s_min = s[rows, j]
        closer = s_min < best
        best[closer] = s_min[closer]
        seg_len = np.sqrt(self._seg_len2[j])
        # |cos| between ray and normal = |cross(d, e)| / |e|
        cos_inc[closer] = np.abs(denom[rows, j] / seg_len)[closer]
        if surface is not None:
            surface[closer] = j[closer]
            along[closer] = (u[rows, j] * seg_len)[closer]

    # --- distances -----------------------------------------------------------------------

    def closest_points(self, x, y):
        """Distance from (x, y) to every wall segment and obstacle surface, and those points.

        Returns (distance_m (L,), points (L, 2)) over the M segments then the K obstacles;
        an obstacle's distance is negative when (x, y) is inside it.
        """
        sx, sy = self._seg_start[:, 0], self._seg_start[:, 1]
        ex, ey = self._seg_vec[:, 0], self._seg_vec[:, 1]
        t = np.clip(((x - sx) * ex + (y - sy) * ey) / self._seg_len2, 0.0, 1.0)
        seg_pts = self._seg_start + t[:, None] * self._seg_vec
        seg_d = np.hypot(seg_pts[:, 0] - x, seg_pts[:, 1] - y)
        if not len(self.obstacles):
            return seg_d, seg_pts
        cx, cy, r = self.obstacles[:, 0], self.obstacles[:, 1], self.obstacles[:, 2]
        centre_d = np.hypot(cx - x, cy - y)
        safe = np.maximum(centre_d, PARALLEL_EPS)
        obs_pts = np.column_stack((cx + (x - cx) * r / safe, cy + (y - cy) * r / safe))
        return (np.concatenate((seg_d, centre_d - r)),
                np.vstack((seg_pts, obs_pts)) if len(obs_pts) else seg_pts)

    def distance_to_nearest(self, x, y):
        """Distance (m) from (x, y) to the nearest wall or obstacle surface; inf if none.

        Negative when the point is inside an obstacle.
        """
        d, _ = self.closest_points(x, y)
        return float(d.min()) if len(d) else math.inf


def _rays_vs_circles(ox, oy, dx, dy, circles, best, cos_inc, surface=None, along=None,
                     first_surface=0):
    """Ray o + s*d (|d| = 1) against circles: s = -b - sqrt(b^2 - c), b = d.(o-c),
    c = |o-c|^2 - r^2; rays starting inside a circle see nothing of it. Circle j is
    surface first_surface + j."""
    fx, fy = ox - circles[:, 0], oy - circles[:, 1]
    r = circles[:, 2]
    b = dx[:, None] * fx[None, :] + dy[:, None] * fy[None, :]                    # (N, J)
    c = (fx * fx + fy * fy - r * r)[None, :]
    disc = b * b - c
    hit = (disc >= 0.0) & (c > 0.0)
    s = -b - np.sqrt(np.where(hit, disc, 0.0))
    s = np.where(hit & (s > 0.0), s, np.inf)
    j = np.argmin(s, axis=1)
    rows = np.arange(len(dx))
    s_min = s[rows, j]
    closer = s_min < best
    if not closer.any():
        return
    best[closer] = s_min[closer]
    # normal at the hit point: (o + s*d - centre) / r; cos = |d . normal| (rays that hit
    # nothing give inf * 0 here, unused)
    with np.errstate(invalid='ignore', divide='ignore'):
        hx = fx[j] + s_min * dx
        hy = fy[j] + s_min * dy
        cos = np.abs(dx * hx + dy * hy) / r[j]
    cos_inc[closer] = np.clip(cos[closer], 0.0, 1.0)
    if surface is not None:
        surface[closer] = first_surface + j[closer]
        along[closer] = (np.mod(np.arctan2(hy, hx), 2.0 * math.pi) * r[j])[closer]
