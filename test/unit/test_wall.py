"""WallFollow's pure floors: the wall fit (perception/wall.py) and the law and corner machine
(control/wall_law.py), on synthetic Neato scans and on the real wall-follow recordings."""
import math
import os

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control import wall_law as law
from warmup_project.geometry import Pose2D, compose, to_local, wrap_angle, wrap_half_turn
from warmup_project.perception import wall as wallp

DEG = math.pi / 180.0


# --- synthetic scans -------------------------------------------------------------------

# missing beams come in runs (../shared/NEATO.md): lognormal run lengths fitted to the
# recordings' medians and 90th percentiles (missing 8 and 52 beams, returns 5 and 28)
Z90 = 1.2816
MISS_RUN = (math.log(8.0), math.log(52.0 / 8.0) / Z90)
HIT_RUN = (math.log(5.0), math.log(28.0 / 5.0) / Z90)


def cast(segments, pose, noise_m=0.0, missing=False, rng=None):
    """The Neato's 361 ranges from base_link pose (x, y, yaw) in a world of segments.

    missing: lose beams in runs like the recordings (70-80 % of them); lost beams read 0.0
    as on the robot.
    """
    rng = rng if rng is not None else np.random.default_rng(0)
    lx, ly, lyaw = compose(pose, neato.LASER_POSE)
    beams = np.arange(neato.SCAN_BEAMS)
    angles = lyaw + neato.SCAN_ANGLE_MIN_RAD + neato.SCAN_INCREMENT_RAD * beams
    dx, dy = np.cos(angles), np.sin(angles)
    best = np.full(neato.SCAN_BEAMS, np.inf)
    for (x1, y1), (x2, y2) in segments:
        ex, ey = x2 - x1, y2 - y1
        den = dx * ey - dy * ex
        with np.errstate(divide='ignore', invalid='ignore'):
            t = ((x1 - lx) * ey - (y1 - ly) * ex) / den
            u = ((x1 - lx) * dy - (y1 - ly) * dx) / den
        hit = (np.abs(den) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
        best = np.where(hit & (t < best), t, best)
    r = best + rng.normal(0.0, noise_m, best.shape) if noise_m else best.copy()
    r[~np.isfinite(r) | (r > neato.SCAN_RANGE_MAX_M) | (r < neato.MIN_VISIBLE_RANGE_M)] = 0.0
    if missing:
        lost = np.zeros(len(r), dtype=bool)
        i = int(rng.integers(0, len(r)))
        end = i + len(r)
        while i < end:
            n = int(math.ceil(rng.lognormal(*MISS_RUN)))
            lost[np.arange(i, min(i + n, end)) % len(r)] = True
            i += n + int(math.ceil(rng.lognormal(*HIT_RUN)))
        r[lost] = 0.0
    r[-1] = r[0]
    return r


def points(segments, pose=(0.0, 0.0, 0.0), **kw):
    return neato.scan_to_points(cast(segments, pose, **kw), neato.SCAN_ANGLE_MIN_RAD,
                                neato.SCAN_INCREMENT_RAD).xy


def straight_wall(side_sign, distance_m, angle_rad, half_length_m=4.0):
    """A wall in base_link at perpendicular distance on a side, running at angle_rad."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    foot = (-s * side_sign * distance_m, c * side_sign * distance_m)
    return [((foot[0] - c * half_length_m, foot[1] - s * half_length_m),
             (foot[0] + c * half_length_m, foot[1] + s * half_length_m))]


FINDER = wallp.WallFinder()


# --- the wall fit ------------------------------------------------------------------------

def test_parallel_left_wall_exact():
    w = FINDER.compute(points(straight_wall(1, 0.5, 0.0)))
    assert w.side == 'left'
    assert w.distance_m == pytest.approx(0.5, abs=0.005)
    assert abs(w.angle_rad) < 0.5 * DEG
    assert w.inliers >= 20
    assert w.nearest_xy[1] == pytest.approx(0.5, abs=0.01)


@pytest.mark.parametrize('side_sign', [1, -1])
@pytest.mark.parametrize('distance_m', [0.3, 0.5, 0.9, 1.5])
@pytest.mark.parametrize('angle_deg', [-30.0, -10.0, 0.0, 20.0])
def test_walls_with_missing_beams_and_noise(side_sign, distance_m, angle_deg):
    """Beams missing in runs as on the robot, 5 mm noise: whenever a wall is found (a run can
    swallow most of it), its side, distance and angle hold; found in most scans."""
    segs = straight_wall(side_sign, distance_m, angle_deg * DEG)
    found = 0
    seeds = 8
    for seed in range(seeds):
        xy = points(segs, noise_m=0.005, missing=True, rng=np.random.default_rng(seed))
        w = FINDER.compute(xy)
        if w is None:
            continue
        found += 1
        assert w.side == ('left' if side_sign > 0 else 'right')
        assert w.distance_m == pytest.approx(distance_m, abs=0.02)
        assert abs(wrap_angle(w.angle_rad - angle_deg * DEG)) < 3.0 * DEG
    assert found >= seeds - 2


def test_angle_sign_convention():
    """Robot turned 20 degrees towards a left wall: the wall runs to the right, angle -20 deg."""
    segs = [((-5.0, 0.5), (5.0, 0.5))]
    w = FINDER.compute(points(segs, pose=(0.0, 0.0, 20.0 * DEG)))
    assert w.angle_rad == pytest.approx(-20.0 * DEG, abs=0.5 * DEG)
    assert w.side == 'left'
    assert w.end_xy[0] > w.start_xy[0]           # end is the forward end


def test_angle_range_is_half_open():
    for a in (-math.pi / 2, math.pi / 2, math.pi, -math.pi, 0.0, 3.0):
        assert -math.pi / 2 <= wrap_half_turn(a) < math.pi / 2


def test_front_and_back_walls():
    front = FINDER.compute(points([((0.7, -3.0), (0.7, 3.0))]))
    assert front.side == 'front'
    assert front.distance_m == pytest.approx(0.7, abs=0.01)
    back = FINDER.compute(points([((-0.6, -3.0), (-0.6, 3.0))]))
    assert back.side == 'back'


def test_no_wall():
    assert FINDER.compute(np.zeros((0, 2))) is None
    assert FINDER.compute(points([])) is None
    specks = np.array([[0.4, 0.4], [1.0, -1.2], [-0.8, 2.0]])
    assert FINDER.compute(specks) is None


def test_nan_and_inf_points_are_ignored():
    xy = points(straight_wall(-1, 0.6, 0.0))
    xy = np.vstack([xy, [[np.nan, 0.1], [np.inf, 0.2]]])
    w = FINDER.compute(xy)
    assert w.side == 'right' and w.distance_m == pytest.approx(0.6, abs=0.01)


def test_a_speck_nearer_than_the_wall_is_skipped():
    xy = points(straight_wall(1, 0.8, 0.0))
    xy = np.vstack([xy, [[0.3, -0.2]]])        # a lone return (a chair leg, noise)
    w = FINDER.compute(xy)
    assert w.side == 'left' and w.distance_m == pytest.approx(0.8, abs=0.01)


def test_sector_picks_the_followed_side():
    """In a corridor, the left sector gives the left wall even when the right one is nearer."""
    segs = [((-5.0, 0.9), (5.0, 0.9)), ((-5.0, -0.4), (5.0, -0.4))]
    xy = points(segs)
    assert FINDER.compute(xy).side == 'right'
    left = FINDER.compute(xy, sector_rad=wallp.SIDE_SECTORS['left'])
    assert left.side == 'left' and left.distance_m == pytest.approx(0.9, abs=0.01)


def test_missing_beam_model_is_like_the_robot():
    lost = [np.mean(cast(straight_wall(1, 0.5, 0.0, 20.0), (0, 0, 0), missing=True,
                         rng=np.random.default_rng(seed)) == 0.0) for seed in range(50)]
    assert 0.65 <= np.mean(lost) <= 0.85


def test_repeatable():
    xy = points(straight_wall(1, 0.5, 0.1), noise_m=0.005, missing=True)
    assert FINDER.compute(xy) == FINDER.compute(xy)


def test_inside_corner_ahead():
    """A left wall and a wall across the way 0.9 m ahead: the side fit, the free distance."""
    segs = [((-3.0, 0.5), (0.9, 0.5)), ((0.9, 0.5), (0.9, -3.0))]
    xy = points(segs)
    left = FINDER.compute(xy, sector_rad=wallp.SIDE_SECTORS['left'])
    assert left.distance_m == pytest.approx(0.5, abs=0.01) and abs(left.angle_rad) < DEG
    half = neato.ROBOT_RADIUS_M + 0.05
    assert wallp.free_ahead_m(xy, half) == pytest.approx(0.9, abs=0.02)
    front = FINDER.compute(xy, sector_rad=(-0.6, 0.6))
    assert front.side == 'front'
    assert wallp.line_crossing_ahead_m(front, half, half) == pytest.approx(0.9, abs=0.02)


def test_wall_across_the_way_seen_only_off_to_one_side():
    """The strip ahead lost to missing beams: the fitted line still says the way is blocked."""
    segs = [((0.8, 0.3), (0.8, 2.0))]            # only the part left of the strip exists
    xy = points(segs)
    half = neato.ROBOT_RADIUS_M + 0.05
    assert wallp.free_ahead_m(xy, half) == float('inf')
    front = FINDER.compute(xy, sector_rad=(-1.2, 1.2))
    assert wallp.line_crossing_ahead_m(front, half, reach_m=half) == pytest.approx(0.8, abs=0.02)
    assert wallp.line_crossing_ahead_m(None, half, half) == float('inf')
    side = FINDER.compute(points(straight_wall(1, 0.5, 0.0)))
    assert wallp.line_crossing_ahead_m(side, half, half) == float('inf')


def test_outside_corner_the_wall_ends():
    """A left wall that ends 0.3 m ahead: the fitted segment's forward end is there."""
    segs = [((-3.0, 0.5), (0.3, 0.5)), ((0.3, 0.5), (0.3, 3.0))]
    w = FINDER.compute(points(segs), sector_rad=wallp.SIDE_SECTORS['left'])
    assert w.distance_m == pytest.approx(0.5, abs=0.01)
    assert w.end_xy[0] == pytest.approx(0.3, abs=0.03)


# --- the law ---------------------------------------------------------------------------------

LAW = law.WallLaw(distance_m=0.5, linear_mps=0.2)


def test_law_parallel_at_distance_drives_straight():
    assert LAW.compute(1, 0.5, 0.0) == pytest.approx((0.2, 0.0))
    assert LAW.compute(-1, 0.5, 0.0) == pytest.approx((0.2, 0.0))


def test_law_signs():
    assert LAW.compute(1, 0.7, 0.0)[1] > 0      # left wall too far: turn left, towards it
    assert LAW.compute(1, 0.3, 0.0)[1] < 0      # too close: turn right
    assert LAW.compute(-1, 0.7, 0.0)[1] < 0     # right wall too far: turn right
    assert LAW.compute(-1, 0.3, 0.0)[1] > 0
    # nosing into a left wall (the wall runs to the right, angle < 0): turn right
    assert LAW.compute(1, 0.5, -0.2)[1] < 0
    # nosing into a right wall (angle > 0): turn left
    assert LAW.compute(-1, 0.5, 0.2)[1] > 0


def test_law_clamps_the_distance_error_and_slows_when_askew():
    far = LAW.compute(1, 3.0, 0.0)[1]
    assert far == pytest.approx(LAW.kp_dist * LAW.max_dist_error_m)
    v_askew, _ = LAW.compute(1, 0.5, 0.8)
    assert v_askew < 0.2 and v_askew >= 0.2 * LAW.min_speed_fraction


def test_law_is_a_damped_loop():
    """Pure kinematics on an ideal left wall: from 0.8 m and 20 deg off to 0.5 m, no overshoot
    of more than 2 cm, settled within 15 s."""
    y, th, dt = -0.3, 20.0 * DEG, 0.05       # y: robot's offset from the desired line (left +)
    closest = 0.0
    for _ in range(int(15.0 / dt)):
        d, a = 0.5 - y, -th      # the wall is at y = +0.5 beyond the desired line
        v, w = LAW.compute(1, d, a)
        y += v * math.sin(th) * dt
        th += w * dt
        closest = max(closest, y)
    assert abs(y) < 0.005 and abs(th) < 0.5 * DEG
    assert closest < 0.02


def test_point_as_wall():
    assert law.point_as_wall(1, (0.0, 0.5)) == pytest.approx((0.5, 0.0))
    assert law.point_as_wall(-1, (0.0, -0.5)) == pytest.approx((0.5, 0.0))
    d, a = law.point_as_wall(1, (-0.1, 0.5))     # corner falling behind on the left
    assert a > 0                                 # the law then turns left, round it


# --- the corner machine, closed loop on synthetic geometry ----------------------------------

def drive(segments, start, side_sign, seconds, dt=0.1, missing=False, seed=0):
    """Run perception + machine on exact kinematics in a world of segments; returns the path."""
    rng = np.random.default_rng(seed)
    m = law.WallFollowMachine(side_sign, law.WallLaw(distance_m=0.5, linear_mps=0.2))
    side = 'left' if side_sign > 0 else 'right'
    half = neato.ROBOT_RADIUS_M + 0.05
    pose = Pose2D(*start)
    path = []
    for _ in range(int(seconds / dt)):
        xy = points(segments, pose, noise_m=0.003 if missing else 0.0, missing=missing, rng=rng)
        view = wallp.look(FINDER, xy, side, half)
        v, om = neato.clamp_twist(*m.step(pose, view.side_wall, view.ahead_m, view.across))
        th = pose.yaw + 0.5 * om * dt
        pose = Pose2D(pose.x + v * math.cos(th) * dt, pose.y + v * math.sin(th) * dt,
                      wrap_angle(pose.yaw + om * dt))
        path.append((pose, m.state))
    return m, path


def nearest_distance(segments, p):
    best = float('inf')
    for (x1, y1), (x2, y2) in segments:
        ex, ey = x2 - x1, y2 - y1
        u = max(0.0, min(1.0, ((p[0] - x1) * ex + (p[1] - y1) * ey) / (ex * ex + ey * ey)))
        best = min(best, math.hypot(x1 + u * ex - p[0], y1 + u * ey - p[1]))
    return best


def test_machine_inside_corner():
    """Left wall y = 0.5 ending in a wall across at x = 3: turn right, follow it at 0.5 m."""
    segs = [((-2.0, 0.5), (3.0, 0.5)), ((3.0, 0.5), (3.0, -9.0))]
    m, path = drive(segs, (0.0, 0.1, 0.0), 1, 40.0)
    states = [s for _, s in path]
    assert law.INSIDE in states
    end, _ = path[-1]
    assert end.y < -2.0 and end.x == pytest.approx(2.5, abs=0.03)
    assert abs(wrap_angle(end.yaw + math.pi / 2)) < 2.0 * DEG
    assert min(nearest_distance(segs, (p.x, p.y)) for p, _ in path) > neato.ROBOT_RADIUS_M + 0.1
    assert m.corners == 1 and m.state == law.FOLLOW
    # the corner's arc ends at the distance, parallel: 1 m after it the robot is settled
    after = [p for p, _ in path if p.y < -1.0]
    assert max(abs(p.x - 2.5) for p in after) < 0.02
    assert max(abs(wrap_angle(p.yaw + math.pi / 2)) for p in after) < 2.0 * DEG


def test_machine_started_deep_in_a_corner_does_not_spin_there_for_good():
    """Started 0.22 m from the left wall and 0.22 m from the wall ahead (a 4 m room's corner):
    the wall beside was nearer than the band, so no fit ever ended the inside corner, and the
    robot turned on the spot for as long as it ran (37 rad in 60 s). A wall beside nearer
    than the band ends the corner too; the law takes the robot out to its distance."""
    room = [((-2.0, -2.0), (2.0, -2.0)), ((2.0, -2.0), (2.0, 2.0)), ((2.0, 2.0), (-2.0, 2.0)),
            ((-2.0, 2.0), (-2.0, -2.0))]
    m, path = drive(room, (1.78, 1.78, 0.0), 1, 40.0)
    left_s = next(k for k, (p, _) in enumerate(path)
                  if math.hypot(p.x - 1.78, p.y - 1.78) > 0.5) * 0.1
    assert left_s < 10.0, 'still in the corner after %.0f s' % left_s
    later = [nearest_distance(room, (p.x, p.y)) for p, s in path[200:] if s == law.FOLLOW]
    assert later and np.median(later) == pytest.approx(0.5, abs=0.05)
    assert m.spins == 0


def test_an_inside_corner_that_never_ends_is_reported_each_full_turn_and_never_drives_on():
    """The backstop: a machine kept in its inside corner (blocked ahead, no wall beside)
    counts each full turn in spins (the node warns) and never drives forward into the way."""
    m = law.WallFollowMachine(1, law.WallLaw(distance_m=0.5))
    m._go(law.INSIDE)
    yaw, forward = 0.0, []
    for _ in range(400):
        v, w = m.step(Pose2D(0.0, 0.0, wrap_angle(yaw)), None, 0.1)
        forward.append(v)
        yaw += w * 0.1
    assert m.state == law.INSIDE and max(forward) <= 0.0
    assert m.spins == int(abs(yaw) // (2.0 * math.pi))


def test_corner_arc_ends_parallel_at_the_distance():
    m = law.WallFollowMachine(1, law.WallLaw(distance_m=0.5))
    v, w = m._corner_arc(0.15, math.pi / 2)          # wall across 0.65 m ahead
    assert v == pytest.approx(m.corner_linear_mps) and w == pytest.approx(-v / 0.15)
    assert m._corner_arc(0.0, math.pi / 2) == (0.0, -m.corner_turn_radps)   # on the spot
    v, w = m._corner_arc(1.0, math.pi / 2)           # far: mostly straight on
    assert v == pytest.approx(m.corner_linear_mps) and abs(w) < 0.2


def test_line_seen_from():
    d, a = law.line_seen_from(Pose2D(0.0, 0.0, 0.0), (1.0, -1.0), (1.0, 1.0))
    assert d == pytest.approx(1.0) and abs(a) == pytest.approx(math.pi / 2)
    d, a = law.line_seen_from(Pose2D(0.0, 0.0, math.pi / 4), (1.0, -1.0), (1.0, 1.0))
    assert d == pytest.approx(1.0) and a == pytest.approx(math.pi / 4)


def test_machine_outside_corner():
    """Right wall y = -0.5 that ends at x = 2 and turns away: circle the end, follow on."""
    segs = [((-2.0, -0.5), (2.0, -0.5)), ((2.0, -0.5), (2.0, -9.0))]
    m, path = drive(segs, (0.0, 0.0, 0.0), -1, 40.0)
    states = [s for _, s in path]
    assert law.OUTSIDE in states
    end, _ = path[-1]
    assert end.y < -2.5 and end.x == pytest.approx(2.5, abs=0.03)
    assert abs(wrap_angle(end.yaw + math.pi / 2)) < 2.0 * DEG
    assert min(nearest_distance(segs, (p.x, p.y)) for p, _ in path[20:]) > 0.4
    assert m.corners == 1


def test_machine_corners_with_missing_beams():
    """The same two corners with beams missing in runs as on the robot: through, no contact."""
    inside = [((-2.0, 0.5), (3.0, 0.5)), ((3.0, 0.5), (3.0, -9.0))]
    outside = [((-2.0, -0.5), (2.0, -0.5)), ((2.0, -0.5), (2.0, -9.0))]
    for seed in range(3):
        for segs, side in ((inside, 1), (outside, -1)):
            m, path = drive(segs, (0.0, 0.0 if side < 0 else 0.1, 0.0), side, 40.0,
                            missing=True, seed=seed)
            end, _ = path[-1]
            assert end.y < -2.0 and end.x == pytest.approx(2.5, abs=0.05), (seed, side, end)
            assert min(nearest_distance(segs, (p.x, p.y)) for p, _ in path) > \
                neato.ROBOT_RADIUS_M + 0.1


def test_machine_searches_then_follows():
    m = law.WallFollowMachine(1)
    pose = Pose2D(0.0, 0.0, 0.0)
    assert m.step(pose, None, float('inf')) == pytest.approx((m.law.linear_mps, 0.0))
    assert m.state == law.SEARCH
    w = FINDER.compute(points(straight_wall(1, 0.5, 0.0)))
    m.step(pose, w, float('inf'))
    assert m.state == law.FOLLOW


def test_machine_inside_corner_needs_a_clear_way_for_several_steps():
    m = law.WallFollowMachine(1, clear_steps=3)
    pose = Pose2D(0.0, 0.0, 0.0)
    w = FINDER.compute(points(straight_wall(1, 0.5, 0.0)))
    m.step(pose, w, float('inf'))
    v, om = m.step(pose, w, 0.5)                  # a wall ahead: turn away from the left wall
    assert m.state == law.INSIDE and om < 0
    m.step(pose, w, float('inf'))                 # one scan misses the wall ahead
    assert m.state == law.INSIDE
    m.step(pose, w, float('inf'))
    m.step(pose, w, float('inf'))
    assert m.state == law.FOLLOW


def test_machine_ignores_a_glimpse_of_another_wall():
    m = law.WallFollowMachine(1)
    pose = Pose2D(0.0, 0.0, 0.0)
    good = FINDER.compute(points(straight_wall(1, 0.5, 0.0)))
    for _ in range(8):
        m.step(pose, good, float('inf'))
    glitch = FINDER.compute(points(straight_wall(1, 0.45, 20.0 * DEG)))
    v, om = m.step(pose, glitch, float('inf'))
    assert om == pytest.approx(0.0, abs=1e-6)     # still steering on the tracked wall
    far_across = FINDER.compute(points([((1.5, -3.0), (1.5, 3.0))]))
    for _ in range(20):                           # a wall across the way is never switched to
        m.step(pose, far_across, float('inf'))
    assert m.tracked.seen_from(pose)[0] == pytest.approx(0.5, abs=0.01)


def test_machine_rejects_a_bad_side():
    with pytest.raises(ValueError):
        law.WallFollowMachine(0)


# --- real data: the wall-follow recordings ----------------------------------------------------

def bags_dir():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.environ.get('WARMUP_BAGS') or os.path.normpath(
        os.path.join(here, '..', '..', '..', 'shared', 'bags'))


def bag_scans(name):
    path = os.path.join(bags_dir(), name)
    if not os.path.exists(path):
        pytest.skip('recording %s not found (set WARMUP_BAGS to the bags folder)' % path)
    rosbag = pytest.importorskip('rosbag', reason='the rosbag Python API is not installed')
    with rosbag.Bag(path) as bag:
        return [neato.scan_from_msg(m) for _, m, _ in bag.read_messages(topics=['/scan'])]


@pytest.mark.parametrize('name, side, distance_m, min_share', [
    # the 2017 run opens with the robot facing the wall askew (the foot of the perpendicular
    # lies ahead, 'front'), for 49 of its 161 scans; the 2018 run is beside its wall throughout
    ('wall_follow_right_2017.bag', 'right', 0.46, 0.65),
    ('wall_follow_left_2018.bag', 'left', 0.87, 0.95),
])
def test_recordings(name, side, distance_m, min_share):
    scans = bag_scans(name)
    assert len(scans) > 100
    nearest = [FINDER.compute(s.xy) for s in scans]
    on_side = [FINDER.compute(s.xy, sector_rad=wallp.SIDE_SECTORS[side]) for s in scans]
    found = [w for w in nearest if w is not None]
    assert len(found) == len(scans)                               # a wall in every scan
    sides = [w.side for w in found]
    assert max(set(sides), key=sides.count) == side               # the median side
    share = sides.count(side) / float(len(sides))
    assert share >= min_share
    beside = [w for w in found if abs(w.angle_rad) < 30.0 * DEG]  # robot roughly along the wall
    assert sum(w.side == side for w in beside) == len(beside)
    assert np.median([w.distance_m for w in found]) == pytest.approx(distance_m, abs=0.1)
    # steady: the side fit changes little from one scan to the next (5 Hz)
    d = np.array([w.distance_m for w in on_side if w is not None])
    assert len(d) == len(scans)
    assert np.percentile(np.abs(np.diff(d)), 95) < 0.02
    print('%s: side %s in %.0f %% of scans (%.0f %% when along the wall), median distance '
          '%.3f m' % (name, side, 100 * share, 100.0, np.median([w.distance_m for w in found])))
