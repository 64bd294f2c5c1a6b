"""Judging a run from ground truth: plain samples in, figures (a JSON-ready dict) out.

Pure: no rospy. The node (score_node.py) feeds a Scorer with the simulator's
ground-truth poses, the person's poses, the bump switches and the commands; any
test or tool can feed it arrays instead.

    s = Scorer(ScoreConfig(task='square', side_m=1.0))
    s.add_pose(t_s, x_m, y_m, yaw_rad, linear_mps, angular_radps)   # world frame
    s.add_bump(t_s, pressed)
    s.add_person(t_s, x_m, y_m)
    s.figures()      # {'duration_s': ..., 'closure_error_m': ..., ...}

How a path is cut into sides and corners, and how far it stays from the world's
surfaces: score_path.py. A turn after the last side (a square that ends facing its
start heading) is a corner too, measured from the last side's heading to the final
yaw; where two sides' lines are near parallel, the corner point is the mean position
of the turn.

Figures (keys), every length in m, time in s, angle in degrees:
  common  duration_s, path_length_m, bumps (rising edges of any switch), contact_s,
          max_speed_at_bump_mps (the highest ground-truth speed in the bump_window_s
          before each press; 0 without bumps), cmd_count, touches (rising edges of the
          body touching anything, by ground truth: add_contact; None when none was given),
          min_clearance_m (the smallest gap between the body and a wall or obstacle; None
          without a world)
  square  closure_error_m, closure_heading_deg, corners_deg (absolute turn angles),
          corners_signed_deg (+ left), sides_m, square_time_s (first motion to stop)
  wall    wall_distance_m (median), wall_distance_p05_m, wall_distance_p95_m,
          wall_within_band_fraction, wall_heading_error_deg (median abs), corners,
          wall_samples (how many samples were judged: on a straight at least settle_s
          after it began, heading within ALONG_WALL_DEG of the nearest surface)
  person  person_distance_m (median), person_within_band_fraction (time-weighted, from the
          first sample in the band, or person_find_s after the first, whichever is first),
          person_losses, min_person_distance_m, person_samples
  goal    goal_reached, time_to_goal_s, final_goal_distance_m, min_goal_distance_m,
          goal_x_m, goal_y_m (the goal in the world frame)
A figure that cannot be computed (no samples, no world) is None (JSON null).
"""
import json
import math
from collections import namedtuple

import numpy as np

from warmup_project.geometry import to_parent, yaw_from_quaternion
from warmup_project.neato import MAX_LINEAR_MPS, ROBOT_RADIUS_M
from warmup_project.score_path import (MIN_CORNER_DEG, MIN_SIDE_M, MOVING_MPS, NEAR_ZERO,
                                       TURN_RATE_RADPS, heading_error_to_line,
                                       label_samples, line_intersection, nearest_surface,
                                       rates_from_poses, segment_path, true_runs,
                                       turn_between)

TASKS = ('any', 'square', 'wall', 'person', 'goal')

# --- figure thresholds (the segmentation's are in score_path; all are ScoreConfig's) ---
STILL_RATE_RADPS = 0.05    # below this yaw rate and below MOVING_MPS: standing still
WALL_CORNER_MIN_DEG = 45.0 # a wall-follow corner turns at least this much
BUMP_WINDOW_S = 0.5        # the impact speed is the highest speed this long before a press
SETTLE_S = 2.0             # wall: a straight is judged this long after it starts
ALONG_WALL_DEG = 30.0      # wall: a straight more than this off the wall's direction is not along it
LOSS_S = 2.0               # person: out of 2 x band for longer than this is a loss
PERSON_FIND_S = 10.0       # person: the band's share counts from the first sample in the
                           # band, but from this long after the first person sample at the latest
                           # (the follower has this long to find the person and reach the band;
                           # a follower that takes longer is out of the band for the rest)
LOSS_BAND_FACTOR = 2.0
MAX_SAMPLE_GAP_S = 1.0     # time-weighting: a gap longer than this counts as this
TELEPORT_M = 0.3           # a ground-truth pose this much further from the last one than the
                           # robot can drive in between (twice its top speed) was a jump, not a
                           # drive: the simulator was reset (sim/reset keeps its time going on)

ScoreConfig = namedtuple('ScoreConfig', (
    'task side_m follow_m band_m distance_m wall_band_m goal_x goal_y goal_tolerance_m '
    'segments obstacles turn_rate_radps moving_mps min_side_m min_corner_deg settle_s '
    'bump_window_s start_pose person_find_s'))
ScoreConfig.__new__.__defaults__ = (
    'any', 1.0, 0.8, 0.2, 0.5, 0.05, None, None, 0.2,
    None, None, TURN_RATE_RADPS, MOVING_MPS, MIN_SIDE_M, MIN_CORNER_DEG, SETTLE_S,
    BUMP_WINDOW_S, None, PERSON_FIND_S)
ScoreConfig.__doc__ = """What the scorer judges against.

task: one of TASKS; side_m (square); follow_m, band_m (person); distance_m, wall_band_m
(wall); goal_x, goal_y (the goal in the robot's start frame, None = no goal),
goal_tolerance_m (goal); segments (M, 4) x1 y1 x2 y2 and obstacles (K, 3) x y r of the
world, for the wall figures (None = no world); segmentation thresholds as in score_path;
start_pose (x, y, yaw) in world, the frame the goal is given in (None = the first pose
sample, which is wrong if the scorer starts after the robot has moved); person_find_s (person:
the band's share is counted from the first sample in the band or from this long after the
first person sample, whichever comes first)."""


# --- small numeric helpers ---------------------------------------------------------

def pose_sample(msg):
    """(t_s, x_m, y_m, yaw_rad, linear_mps, angular_radps) of a ground-truth nav_msgs/Odometry
    (any object of its shape): what Scorer.add_pose takes."""
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    return (msg.header.stamp.to_sec(), p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w),
            msg.twist.twist.linear.x, msg.twist.twist.angular.z)


def _median(values):
    return float(np.median(values)) if len(values) else None


def _percentile(values, q):
    return float(np.percentile(values, q)) if len(values) else None


def _round(value, digits=4):
    """Floats rounded for JSON; lists rounded element-wise; None and bools as they are."""
    if value is None or isinstance(value, (bool, np.bool_)):
        return None if value is None else bool(value)
    if isinstance(value, (list, tuple)):
        return [_round(v, digits) for v in value]
    if isinstance(value, (int, np.integer)):
        return int(value)
    return round(float(value), digits)


def sample_weights(t):
    """Time weight of each sample: half the gaps to its neighbours, long gaps capped."""
    t = np.asarray(t, dtype=float)
    if len(t) < 2:
        return np.ones(len(t))
    gaps = np.minimum(np.diff(t), MAX_SAMPLE_GAP_S)
    w = np.zeros(len(t))
    w[:-1] += 0.5 * gaps
    w[1:] += 0.5 * gaps
    return w


# --- the scorer ---------------------------------------------------------------------

class Scorer(object):
    """Collects samples of one run and computes its figures on demand."""

    def __init__(self, config=None):
        self.config = config or ScoreConfig()
        if self.config.task not in TASKS:
            raise ValueError('task %r: must be one of %s' % (self.config.task, ', '.join(TASKS)))
        self.clear()

    def clear(self):
        """Forget every sample (a new run, or the simulator was reset)."""
        self._pose = []         # (t, x, y, yaw, v or nan, w or nan)
        self._bump = []         # (t, pressed)
        self._person = []       # (t, x, y)
        self._cmd = []          # (t, v, w)
        self._contact = []      # (t, touching)

    # --- input ---

    def add_pose(self, t_s, x_m, y_m, yaw_rad, linear_mps=None, angular_radps=None):
        """A ground-truth pose (world frame) and, if known, the true twist in base_link.

        Non-finite samples are ignored; returns whether the sample was kept.
        """
        # an unknown or non-finite twist is filled in from the poses
        v = float('nan') if linear_mps is None else float(linear_mps)
        w = float('nan') if angular_radps is None else float(angular_radps)
        v, w = (a if math.isfinite(a) else float('nan') for a in (v, w))
        values = (float(t_s), float(x_m), float(y_m), float(yaw_rad))
        if not all(math.isfinite(a) for a in values):
            return False
        self._pose.append(values + (v, w))
        return True

    def add_bump(self, t_s, pressed):
        """A bump sample; one at a non-finite time is ignored (returns whether it was kept)."""
        if not math.isfinite(t_s):
            return False
        self._bump.append((float(t_s), bool(pressed)))
        return True

    def add_person(self, t_s, x_m, y_m):
        if all(math.isfinite(a) for a in (t_s, x_m, y_m)):
            self._person.append((float(t_s), float(x_m), float(y_m)))

    def add_contact(self, t_s, touching):
        """Whether the body touches anything (ground truth, e.g. the simulator's sim/contact);
        one at a non-finite time is ignored."""
        if not math.isfinite(t_s):
            return False
        self._contact.append((float(t_s), bool(touching)))
        return True

    def add_cmd(self, t_s, linear_mps, angular_radps):
        """A command (counted); one at a non-finite time is ignored."""
        if not math.isfinite(t_s):
            return False
        self._cmd.append((float(t_s), float(linear_mps), float(angular_radps)))
        return True

    def jumped(self, t_s, x_m, y_m):
        """True when a pose at (t_s, x_m, y_m) lies further from the last one kept than the
        robot can drive in between, by TELEPORT_M: the robot was put back (a simulator reset)."""
        if not self._pose:
            return False
        t0, x0, y0 = self._pose[-1][:3]
        reach = 2.0 * MAX_LINEAR_MPS * max(0.0, t_s - t0) + TELEPORT_M
        return math.hypot(x_m - x0, y_m - y0) > reach

    @property
    def pose_count(self):
        return len(self._pose)

    # --- output ---

    def _poses(self):
        """Arrays t, x, y, yaw, v, w of the pose samples, in time order, twist filled in."""
        a = np.array(self._pose, dtype=float).reshape(-1, 6)
        a = a[np.argsort(a[:, 0], kind='stable')]
        t, x, y, yaw, v, w = a.T
        if len(t) and (np.isnan(v).any() or np.isnan(w).any()):
            dv, dw = rates_from_poses(t, x, y, yaw)
            v = np.where(np.isnan(v), dv, v)
            w = np.where(np.isnan(w), dw, w)
        return t, x, y, yaw, v, w

    def figures(self):
        """The figures so far, as a dict ready for json.dumps."""
        task = self.config.task
        t, x, y, yaw, v, w = self._poses()
        out = self._common(t, x, y, v)
        if task in ('any', 'square'):
            out.update(self._square(t, x, y, yaw, v, w))
        if task in ('any', 'wall'):
            out.update(self._wall(t, x, y, yaw, v, w))
        if task in ('any', 'person'):
            out.update(self._person_figures(t, x, y))
        if task in ('any', 'goal'):
            out.update(self._goal(t, x, y, yaw, v, w))
        return {k: _round(val) for k, val in out.items()}

    def to_json(self):
        return json.dumps(self.figures(), sort_keys=True)

    # --- the figures ---

    def _common(self, t, x, y, v):
        out = {'duration_s': float(t[-1] - t[0]) if len(t) else 0.0,
               'path_length_m': float(np.sum(np.hypot(np.diff(x), np.diff(y)))) if len(t) else 0.0,
               'cmd_count': len(self._cmd)}
        bumps, contact_s, presses = 0, 0.0, []
        b = sorted(self._bump, key=lambda s: s[0])    # stable: samples of one time in order
        was = False
        for k, (tb, pressed) in enumerate(b):
            if pressed and not was:
                bumps += 1
                presses.append(tb)
            if pressed and k + 1 < len(b):
                contact_s += min(b[k + 1][0] - tb, MAX_SAMPLE_GAP_S)
            was = pressed
        speed_at = 0.0
        for tb in presses:
            window = (t >= tb - self.config.bump_window_s) & (t <= tb)
            if window.any():
                speed_at = max(speed_at, float(np.max(np.abs(v[window]))))
        out.update(bumps=bumps, contact_s=contact_s, max_speed_at_bump_mps=speed_at)
        out['touches'] = None
        if self._contact:
            touching = [c for _, c in sorted(self._contact, key=lambda s: s[0])]
            out['touches'] = int(sum(1 for k, c in enumerate(touching)
                                     if c and (k == 0 or not touching[k - 1])))
        out['min_clearance_m'] = None
        c = self.config
        if len(t) and (c.segments is not None and len(c.segments) or
                       c.obstacles is not None and len(c.obstacles)):
            gap, _ = nearest_surface(x, y, c.segments, c.obstacles)
            out['min_clearance_m'] = float(np.min(gap)) - ROBOT_RADIUS_M
        return out

    def _moving(self, v, w):
        return (np.abs(v) >= self.config.moving_mps) | (np.abs(w) >= STILL_RATE_RADPS)

    def _segments(self, t, x, y, yaw, v, w):
        c = self.config
        return segment_path(t, x, y, yaw, v, w, c.turn_rate_radps, c.moving_mps, c.min_side_m,
                            c.min_corner_deg)

    def _square(self, t, x, y, yaw, v, w):
        keys = ('closure_error_m', 'closure_heading_deg', 'corners_deg', 'corners_signed_deg',
                'sides_m', 'square_time_s')
        if len(t) < 2:
            return dict.fromkeys(keys)
        yaw_u = np.unwrap(yaw)
        moving = np.flatnonzero(self._moving(v, w))
        sides, corners = self._segments(t, x, y, yaw, v, w)
        # a turn after the last side: from its heading to the final yaw
        if sides and sides[-1].i1 < len(t) - 1:
            last = sides[-1]
            final_turn = turn_between(yaw_u, last.heading_rad, last.i1, yaw[-1], len(t) - 1)
            if abs(final_turn) >= math.radians(self.config.min_corner_deg):
                corners = corners + [final_turn]
        # corner points: where consecutive sides' lines cross
        points = []
        for a, b in zip(sides[:-1], sides[1:]):
            p = line_intersection(a.end_xy, a.heading_rad, b.start_xy, b.heading_rad)
            if p is None:
                p = (0.5 * (a.end_xy[0] + b.start_xy[0]), 0.5 * (a.end_xy[1] + b.start_xy[1]))
            points.append(p)
        lengths = []
        if sides:
            ends = [sides[0].start_xy] + points + [sides[-1].end_xy]
            lengths = [math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in zip(ends[:-1], ends[1:])]
        return {
            'closure_error_m': math.hypot(x[-1] - x[0], y[-1] - y[0]),
            'closure_heading_deg': math.degrees(
                (yaw[-1] - yaw[0] + math.pi) % (2.0 * math.pi) - math.pi),
            'corners_deg': [abs(math.degrees(c)) for c in corners],
            'corners_signed_deg': [math.degrees(c) for c in corners],
            'sides_m': lengths,
            'square_time_s': float(t[moving[-1]] - t[moving[0]]) if len(moving) else 0.0,
        }

    def _wall(self, t, x, y, yaw, v, w):
        c = self.config
        keys = ('wall_distance_m', 'wall_distance_p05_m', 'wall_distance_p95_m',
                'wall_within_band_fraction', 'wall_heading_error_deg', 'corners', 'wall_samples')
        out = dict.fromkeys(keys)
        if len(t) < 2:
            return out
        sides, corners = self._segments(t, x, y, yaw, v, w)
        out['corners'] = sum(1 for a in corners if abs(a) >= math.radians(WALL_CORNER_MIN_DEG))
        have_world = (c.segments is not None and len(np.asarray(c.segments).reshape(-1))) or \
            (c.obstacles is not None and len(np.asarray(c.obstacles).reshape(-1)))
        if not have_world:
            return out
        dist, direction = nearest_surface(x, y, c.segments, c.obstacles)
        labels = label_samples(v, w, c.turn_rate_radps, c.moving_mps)
        straight = labels == 'straight'
        # settled: on a straight run that has lasted settle_s, driving along the nearest
        # surface (not toward it, as on the way to the wall at the start)
        settled = np.zeros(len(t), dtype=bool)
        for i0, i1 in true_runs(straight):
            settled[i0:i1 + 1] = t[i0:i1 + 1] >= t[i0] + c.settle_s
        in_band = np.abs(dist - c.distance_m) <= c.wall_band_m
        heading_error = heading_error_to_line(yaw, direction)
        judged = settled & np.isfinite(dist) & (heading_error <= math.radians(ALONG_WALL_DEG))
        out['wall_samples'] = int(judged.sum())
        if not judged.any():
            return out
        wt = sample_weights(t)[judged]
        d = dist[judged]
        out.update(
            wall_distance_m=_median(d),
            wall_distance_p05_m=_percentile(d, 5),
            wall_distance_p95_m=_percentile(d, 95),
            wall_within_band_fraction=float(np.sum(wt * in_band[judged]) / max(np.sum(wt),
                                                                                 NEAR_ZERO)),
            wall_heading_error_deg=math.degrees(_median(heading_error[judged])))
        return out

    def _person_figures(self, t, x, y):
        c = self.config
        keys = ('person_distance_m', 'person_within_band_fraction', 'person_losses',
                'min_person_distance_m', 'person_samples')
        out = dict.fromkeys(keys)
        if not self._person or len(t) < 1:
            return out
        p = np.array(sorted(self._person), dtype=float)
        tp = p[:, 0]
        keep = (tp >= t[0]) & (tp <= t[-1])
        if not keep.any():
            return out
        tp, px, py = tp[keep], p[keep, 1], p[keep, 2]
        rx, ry = np.interp(tp, t, x), np.interp(tp, t, y)
        d = np.hypot(px - rx, py - ry)
        err = np.abs(d - c.follow_m)
        in_band = err <= c.band_m
        out.update(person_distance_m=_median(d), min_person_distance_m=float(d.min()),
                   person_samples=int(len(d)))
        first = np.flatnonzero(in_band)
        if not len(first):
            out.update(person_within_band_fraction=0.0, person_losses=0)
            return out
        # from the first sample in the band: the follower finds the person and closes in
        # first; but no later than person_find_s (a follower that takes longer is judged
        # out of the band for the rest, not excused)
        late = np.flatnonzero(tp >= tp[0] + c.person_find_s)
        i0 = min(first[0], late[0]) if len(late) else first[0]
        wt = sample_weights(tp[i0:])
        out['person_within_band_fraction'] = float(np.sum(wt * in_band[i0:]) /
                                                   max(np.sum(wt), NEAR_ZERO))
        out['person_losses'] = count_excursions(tp[i0:], err[i0:] > LOSS_BAND_FACTOR * c.band_m,
                                                LOSS_S)
        return out

    def _goal(self, t, x, y, yaw, v, w):
        c = self.config
        keys = ('goal_reached', 'time_to_goal_s', 'final_goal_distance_m', 'min_goal_distance_m',
                'goal_x_m', 'goal_y_m')
        out = dict.fromkeys(keys)
        if c.goal_x is None or c.goal_y is None or len(t) < 1:
            return out
        start = c.start_pose if c.start_pose is not None else (x[0], y[0], yaw[0])
        gx, gy = to_parent(start, (c.goal_x, c.goal_y))
        d = np.hypot(x - gx, y - gy)
        reached = np.flatnonzero(d <= c.goal_tolerance_m)
        out.update(goal_x_m=gx, goal_y_m=gy, final_goal_distance_m=float(d[-1]),
                   min_goal_distance_m=float(d.min()), goal_reached=bool(len(reached)))
        if len(reached):
            moving = np.flatnonzero(self._moving(v, w))
            start = t[moving[0]] if len(moving) else t[0]
            out['time_to_goal_s'] = float(max(t[reached[0]] - start, 0.0))
        return out


def count_excursions(t, outside, min_duration_s):
    """How many runs of `outside` samples last longer than min_duration_s."""
    t = np.asarray(t, dtype=float)
    count = 0
    for i0, i1 in true_runs(np.asarray(outside, dtype=bool)):
        end = t[i1 + 1] if i1 + 1 < len(t) else t[i1]
        if end - t[i0] > min_duration_s:
            count += 1
    return count
