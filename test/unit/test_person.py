"""Person perception (perception/person.py) and the follow law (control/person_law.py).

Synthetic scans are ray-cast here from the Neato's laser (361 beams, 0.0 = no return, the
laser 0.10 m behind the centre and turned by pi) over legs, walls and obstacles, with most
beams missing in runs as on the real robot; then the real recordings in ../shared/bags
(WARMUP_BAGS overrides the folder; skipped when absent).
"""
import math
import os

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.clearance import rear_clearance
from warmup_project.control.person_law import MIN_FOLLOW_M, PersonLaw
from warmup_project.geometry import Pose2D, to_local, to_parent
from warmup_project.perception import person as P

LEG_R = 0.06
LEG_SEP = 0.25
SCAN_DT = 0.2


# --- a small ray caster for synthetic Neato scans ---------------------------------------

def _ray_circle(ox, oy, dx, dy, cx, cy, r):
    fx, fy = ox - cx, oy - cy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    disc = b * b - c
    t = np.where(disc >= 0, -b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    return np.where(t > 0, t, np.inf)


def _ray_segment(ox, oy, dx, dy, a, b):
    ex, ey = b[0] - a[0], b[1] - a[1]
    den = dx * ey - dy * ex
    with np.errstate(divide='ignore', invalid='ignore'):
        t = ((a[0] - ox) * ey - (a[1] - oy) * ex) / den
        u = ((a[0] - ox) * dy - (a[1] - oy) * dx) / den
    ok = (np.abs(den) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
    return np.where(ok, t, np.inf)


def legs_of(cx, cy, heading_rad=0.0):
    """Two leg circles of a person at (cx, cy) walking along heading (legs side by side,
    across it: with heading 0 a person ahead of the robot shows both legs)."""
    ox, oy = -math.sin(heading_rad) * LEG_SEP / 2, math.cos(heading_rad) * LEG_SEP / 2
    return [(cx + ox, cy + oy, LEG_R), (cx - ox, cy - oy, LEG_R)]


def dropout_mask(rng, n, missing_fraction, mean_missing_run=10.0):
    """True where a beam is missing: alternating runs, mean missing run ~mean_missing_run."""
    if missing_fraction <= 0.0:
        return np.zeros(n, dtype=bool)
    mean_present = mean_missing_run * (1.0 - missing_fraction) / missing_fraction
    mask = np.zeros(n, dtype=bool)
    i, missing = int(rng.integers(0, 5)), bool(rng.integers(0, 2))
    while i < n:
        mean = mean_missing_run if missing else mean_present
        k = int(rng.geometric(1.0 / max(1.0, mean)))
        mask[i:i + k] = missing
        i += k
        missing = not missing
    return mask


def render(robot, circles=(), segments=(), rng=None, missing=0.0, noise_m=0.005):
    """A Neato LaserScan's ranges seen from robot (Pose2D in world): 0.0 = no return."""
    lx, ly = to_parent(robot, neato.LASER_POSE[:2])
    angles = neato.SCAN_ANGLE_MIN_RAD + neato.SCAN_INCREMENT_RAD * np.arange(neato.SCAN_BEAMS)
    world = robot.yaw + neato.LASER_YAW_RAD + angles
    dx, dy = np.cos(world), np.sin(world)
    best = np.full(neato.SCAN_BEAMS, np.inf)
    for cx, cy, r in circles:
        best = np.minimum(best, _ray_circle(lx, ly, dx, dy, cx, cy, r))
    for a, b in segments:
        best = np.minimum(best, _ray_segment(lx, ly, dx, dy, a, b))
    if rng is not None and noise_m > 0:
        best = best + rng.normal(0.0, noise_m, best.shape)
    ranges = np.where((best >= neato.MIN_VISIBLE_RANGE_M) & (best <= neato.SCAN_RANGE_MAX_M),
                      best, 0.0)
    if rng is not None and missing > 0:
        ranges[dropout_mask(rng, len(ranges), missing)] = 0.0
    ranges[-1] = ranges[0]
    return ranges


def scan_xy(ranges):
    return neato.scan_to_points(ranges, neato.SCAN_ANGLE_MIN_RAD, neato.SCAN_INCREMENT_RAD).xy


def room(half_m=3.0):
    c = [(-half_m, -half_m), (half_m, -half_m), (half_m, half_m), (-half_m, half_m)]
    return [(c[i], c[(i + 1) % 4]) for i in range(4)]


ORIGIN = Pose2D(0.0, 0.0, 0.0)


# --- the baseline ------------------------------------------------------------------------

def test_window_centroid_averages_the_front_window_only():
    xy = np.array([[1.0, 0.1], [1.2, -0.1], [-1.0, 0.0], [0.5, 3.0], [3.0, 0.0]])
    c = P.window_centroid(xy, math.radians(45), 2.0)
    assert c == pytest.approx((1.1, 0.0))
    assert P.window_centroid(np.zeros((0, 2)), 0.5, 2.0) is None
    assert P.window_centroid(np.array([[-1.0, 0.0]]), 0.5, 2.0) is None


def test_baseline_is_pulled_by_a_wall_in_the_window():
    ranges = render(ORIGIN, legs_of(1.0, 0.0), [((1.6, -2.0), (1.6, 2.0))])
    est = P.CentroidBaseline(math.radians(45), 2.0).update(scan_xy(ranges), 0.0)
    assert est.kind == P.CENTROID
    assert est.x_m > 1.2           # the wall behind drags the "person" away from the legs


# --- clusters, walls, candidates ------------------------------------------------------

def test_clusters_split_at_gaps_and_join_across_the_back():
    xy = np.array([[-1.0, -0.01], [1.0, 0.0], [1.0, 0.05], [1.0, 0.5], [1.0, 0.55],
                   [-1.0, 0.01]])
    groups = P.clusters(P.sort_by_bearing(xy, origin=(0.0, 0.0)), 0.1)
    sizes = sorted(len(g) for g in groups)
    assert sizes == [2, 2, 2]      # the two points behind (+-180 deg) are one cluster
    split = P.clusters(np.array([[1.0, 0.0], [1.0, 0.02], [1.0, 0.04]]), 0.1,
                       split=[False, True, False], wrap=False)
    assert [len(g) for g in split] == [1, 1]


def test_find_walls_takes_the_wall_and_leaves_the_legs():
    rng = np.random.default_rng(3)
    ranges = render(ORIGIN, legs_of(1.0, 0.3), [((1.8, -3.0), (1.8, 3.0))], rng, missing=0.5)
    xy = P.sort_by_bearing(scan_xy(ranges))
    mask, walls = P.find_walls(xy)
    assert len(walls) >= 1
    on_wall = np.abs(xy[:, 0] - 1.8) < 0.05
    assert np.all(mask[on_wall])
    near_legs = np.hypot(xy[:, 0] - 1.0, xy[:, 1] - 0.3) < 0.3
    assert near_legs.any() and not np.any(mask[near_legs])


def test_a_pair_of_legs_is_a_pair_candidate_at_the_person_centre():
    ranges = render(ORIGIN, legs_of(1.2, -0.2))
    cands, _, _, _ = P.detect(scan_xy(ranges))
    pairs = [c for c in cands if c.kind == P.PAIR]
    assert len(pairs) == 1
    assert math.hypot(pairs[0].x_m - 1.2, pairs[0].y_m + 0.2) < 0.05


def test_big_things_and_flat_surfaces_are_not_candidates():
    # a 0.7 m drum, a 1 m box face, a wall: none is person-sized
    ranges = render(ORIGIN, [(1.5, 1.0, 0.35)],
                    [((1.2, -0.9), (1.2, 0.1)), ((2.5, -3.0), (2.5, 3.0))])
    cands, _, _, _ = P.detect(scan_xy(ranges))
    assert [c for c in cands if c.kind != P.LEG] == []


# --- the tracker -------------------------------------------------------------------------

def walk_scene(rng, steps, missing, person_xy, robot=lambda k: ORIGIN, extra=(), walls=None,
               hidden=(), heading_rad=0.0):
    """Yield (k, time, robot pose, true person, xy) for a walking person in a room."""
    walls = room() if walls is None else walls
    for k in range(steps):
        px, py = person_xy(k * SCAN_DT)
        pose = robot(k)
        circles = ([] if k in hidden else legs_of(px, py, heading_rad)) + list(extra)
        ranges = render(pose, circles, walls, rng, missing)
        yield k, k * SCAN_DT, pose, (px, py), scan_xy(ranges)


def walk_past_obstacles(seed):
    """One run of the scene below: (scan of the first estimate or None, scans with an
    estimate, largest estimate error)."""
    rng = np.random.default_rng(seed)
    # the person walks at 0.25 m/s obliquely across the robot's front (one leg partly hiding
    # the other), from 0.8 m to 1.8 m away, passing 0.4 m from a thin post and 0.4 m from a
    # drum's surface, in front of a wall
    heading = math.radians(30)
    vx, vy = 0.25 * math.cos(heading), 0.25 * math.sin(heading)
    person = lambda t: (0.5 + vx * t, -0.6 + vy * t)
    extra = [(2.2, 1.25, 0.35), (1.5, 0.3, 0.02)]
    walls = room() + [((2.8, -3.0), (2.8, 3.0))]
    # a track may start within 2 m, the follower's window depth
    tracker = P.PersonTracker(acquire_bearing_rad=math.radians(60), acquire_range_m=2.0)
    lock, have, errors = None, 0, [0.0]
    for k, t, pose, truth, xy in walk_scene(rng, WALK_STEPS, 0.75, person, extra=extra,
                                            walls=walls, heading_rad=heading):
        est = tracker.update(xy, t, pose)
        if est is not None:
            lock = k if lock is None else lock
            have += 1
            errors.append(math.hypot(est.x_m - truth[0], est.y_m - truth[1]))
    return lock, have, max(errors)


WALK_STEPS = 30
WALK_SEEDS = range(1, 13)


def test_tracker_follows_a_walking_person_by_walls_and_obstacles():
    # 75 % of the beams missing, in runs. A new track waits for 3 sightings, 2 of them
    # person-like; with a leg half hidden these are rare, so the lock may come late. Known
    # limit: a drum in the window, broken by missing beams into leg-sized pieces, can be
    # taken when it is seen twice as a pair before the person is (here it stands just
    # beyond the window, 2.2 m away, as in 2 of these 12 runs with a 2.5 m window it was
    # taken); allowed in at most 1 of the 12 runs.
    clean = 0
    for seed in WALK_SEEDS:
        lock, have, worst = walk_past_obstacles(seed)
        assert lock is not None, 'seed %d: never locked' % seed
        assert have >= 0.8 * (WALK_STEPS - lock), 'seed %d: track not kept' % seed
        clean += worst < 0.3
    assert clean >= len(WALK_SEEDS) - 1


def test_tracker_coasts_through_missing_scans_then_reports_lost():
    rng = np.random.default_rng(7)
    person = lambda t: (1.0, 0.0)
    tracker = P.PersonTracker()
    hidden = set(range(10, 13)) | set(range(20, 40))
    out = []
    for k, t, pose, truth, xy in walk_scene(rng, 40, 0.0, person, hidden=hidden):
        out.append(tracker.update(xy, t, pose))
    assert all(e is not None for e in out[3:20])          # locked, and kept through 0.6 s
    assert [out[k].kind for k in (10, 11, 12)] == [P.COAST] * 3
    assert not out[10].seen and out[12].unseen_s == pytest.approx(0.6)
    lost_after = int(math.ceil(P.COAST_S / SCAN_DT)) + 1
    assert out[20 + lost_after] is None                    # lost after coast_s unseen
    assert all(e is None for e in out[20 + lost_after:])


def _walk_behind_a_panel(seed, half_m, speed_mps):
    """A person walking across 1.7 m in front of the laser behind a panel 0.8 m ahead of
    the robot, 2 * half_m wide: True when the track, once confirmed, is never lost."""
    rng = np.random.default_rng(seed)
    person = lambda t: (1.6, -1.0 + speed_mps * t)                     # noqa: E731
    walls = room() + [((0.8, -half_m), (0.8, half_m))]
    tracker = P.PersonTracker()
    seen = []
    for k, t, pose, truth, xy in walk_scene(rng, 45, 0.3, person, walls=walls,
                                            heading_rad=math.pi / 2):
        seen.append(tracker.update(xy, t, pose) is not None)
    first = seen.index(True)
    return all(seen[first:])


def test_a_person_hidden_behind_something_nearer_is_kept_until_they_come_out():
    # a panel 0.2 m wide hides the person walking at 0.2 m/s past behind it for about 2 s:
    # hidden, not gone, the track is kept (with coast_s alone it was lost in every run, and
    # the follower stood still until they were confirmed anew)
    kept = sum(_walk_behind_a_panel(seed, 0.1, 0.2) for seed in range(1, 9))
    assert kept >= 7
    # hidden for about 4 s, they are lost, as after any HIDDEN_COAST_S unseen (in two runs
    # the track is on the panel's end meanwhile, with coast_s alone too)
    assert sum(_walk_behind_a_panel(seed, 0.25, 0.25) for seed in range(1, 9)) <= 2


def test_a_walker_hidden_for_two_scans_keeps_their_speed_then_it_fades():
    # missing beams hide a walking person for a scan or two all the time; a velocity that
    # faded at once made the follower's feed-forward too small, and it trailed by 6 cm
    rng = np.random.default_rng(3)
    speed = 0.2
    person = lambda t: (0.8 + speed * t, 0.0)
    tracker = P.PersonTracker()
    hidden = {20, 21} | set(range(30, 35))
    out = {}
    for k, t, pose, truth, xy in walk_scene(rng, 35, 0.0, person, hidden=hidden):
        out[k] = tracker.update(xy, t, pose)
    assert out[19].vx_mps == pytest.approx(speed, abs=0.03)
    assert out[21].kind == P.COAST and out[21].vx_mps == pytest.approx(out[19].vx_mps)
    assert out[34].kind == P.COAST and out[34].vx_mps < 0.6 * out[29].vx_mps   # 1 s unseen


def test_a_laser_outage_does_not_lose_the_walker():
    # a blind, frozen or refused laser: the controller stands, no scan reaches the tracker for
    # 3 s, and the person walks on; then missing beams hide them in the first two scans back.
    # The 3 s were not spent looking for them: the track comes back coasting and is matched
    # again, and the robot follows at once instead of waiting for a new track to be confirmed
    # from further away (until the outage counted as unseen, the track was lost at once).
    rng = np.random.default_rng(5)
    speed = 0.2
    person = lambda t: (0.8 + speed * t, 0.0)
    tracker = P.PersonTracker()
    out = {}
    for k, t, pose, truth, xy in walk_scene(rng, 60, 0.0, person, hidden={35, 36}):
        if 20 <= k < 35:                                    # 3 s without a scan
            continue
        out[k] = (tracker.update(xy, t, pose), truth)
    assert [out[k][0].kind for k in (35, 36)] == [P.COAST] * 2
    back, truth = out[37]
    assert back is not None and back.kind != P.COAST       # matched on the first scan seen
    assert math.hypot(back.x_m - truth[0], back.y_m - truth[1]) < 0.15
    assert all(e is not None for e, _ in list(out.values())[5:])


@pytest.mark.parametrize('seed', range(6))
def test_a_wall_is_never_taken_for_a_person(seed):
    rng = np.random.default_rng(100 + seed)
    tracker = P.PersonTracker(acquire_bearing_rad=math.pi, acquire_range_m=2.5)
    # a room corner ahead, the robot turning slowly in place: walls only, 70-80 % missing
    for k in range(60):
        pose = Pose2D(1.2, 1.0, 0.05 * k)
        ranges = render(pose, (), room(2.0) + [((-2.0, 0.5), (0.0, 0.5))], rng,
                        missing=0.7 + 0.1 * (k % 2))
        assert tracker.update(scan_xy(ranges), k * SCAN_DT, pose) is None


def test_tracker_keeps_a_standing_person_while_the_robot_turns():
    tracker = P.PersonTracker()
    rng = np.random.default_rng(11)
    person_world = (1.0, 0.2)
    for k in range(20):
        pose = Pose2D(0.0, 0.0, 0.08 * k)      # 0.4 rad/s in place
        ranges = render(pose, legs_of(*person_world), room(), rng, missing=0.5)
        est = tracker.update(scan_xy(ranges), k * SCAN_DT, pose)
        if k >= P.CONFIRM_SCANS + 1:
            assert est is not None
            local = to_local(pose, person_world)
            # within half the leg separation: a lone leg may stand for the person a while
            assert math.hypot(est.x_m - local[0], est.y_m - local[1]) < 0.15
            assert math.hypot(est.vx_mps, est.vy_mps) < 0.3    # it does not walk


def test_tracker_predict_between_scans_and_after_an_odometry_jump():
    tracker = P.PersonTracker()
    for k in range(6):
        tracker.update(scan_xy(render(ORIGIN, legs_of(1.0 + 0.05 * k, 0.0))), k * SCAN_DT,
                       ORIGIN)
    est = tracker.predict(5 * SCAN_DT + 0.1, Pose2D(0.1, 0.0, 0.0))
    assert est.x_m == pytest.approx(1.25 - 0.1 + 0.025, abs=0.05)   # moved with the robot
    jumped = Pose2D(3.0, 0.0, 0.0)
    assert tracker.update(scan_xy(render(jumped, [])), 6 * SCAN_DT, jumped) is None
    assert tracker.track_odom is None


def test_tracker_resets_when_time_goes_backwards():
    tracker = P.PersonTracker()
    for k in range(5):
        tracker.update(scan_xy(render(ORIGIN, legs_of(1.0, 0.0))), 10.0 + k * SCAN_DT)
    assert tracker.estimate is not None
    assert tracker.update(scan_xy(render(ORIGIN, legs_of(1.0, 0.0))), 1.0) is None


def test_tracker_takes_degenerate_scans():
    tracker = P.PersonTracker()
    for t, xy in enumerate([np.zeros((0, 2)), np.array([[np.nan, 1.0]]), np.array([[0.5, 0.5]]),
                            np.full((5, 2), 1.0)]):
        assert tracker.update(xy, float(t)) is None


# --- the law -------------------------------------------------------------------------------

def test_law_is_proportional_on_distance_and_bearing():
    law = PersonLaw(follow_m=0.8, k_distance=1.0, k_bearing=2.0, feedforward=0.0)
    v, w = law.compute(1.0, 0.0)
    assert v == pytest.approx(0.2) and w == 0.0
    v, w = law.compute(0.8, 0.3)
    assert v == pytest.approx(0.0) and w == pytest.approx(0.6)
    v, _ = law.compute(3.0, 0.0)
    assert v == pytest.approx(law.max_linear_mps)
    v, _ = law.compute(1.0, math.radians(100))
    assert v == 0.0                                  # turn first, do not drive sideways


def test_law_feeds_the_persons_speed_forward():
    law = PersonLaw(follow_m=0.8, feedforward=1.0)
    assert law.compute(0.8, 0.0, person_forward_mps=0.2)[0] == pytest.approx(0.2)


def test_law_backs_off_no_faster_than_the_space_behind_allows_and_never_into_something():
    law = PersonLaw(follow_m=0.8, k_distance=1.0, max_reverse_mps=0.3, rear_margin_m=0.15)
    assert law.compute(0.4, 0.0)[0] == pytest.approx(-0.3)
    assert law.compute(0.3, 0.0, person_forward_mps=-0.28)[0] == pytest.approx(-0.3)
    assert law.compute(0.4, 0.0, rear_clearance_m=0.25)[0] == pytest.approx(-0.1)
    assert law.compute(0.4, 0.0, rear_clearance_m=0.1)[0] == 0.0
    assert law.compute(0.4, 0.0, rear_clearance_m=float('nan'))[0] == 0.0
    assert law.compute(float('nan'), 0.0) == (0.0, 0.0)


def test_law_refuses_to_follow_closer_than_the_laser_sees():
    with pytest.raises(ValueError):
        PersonLaw(follow_m=MIN_FOLLOW_M - 0.05)


def test_rear_clearance():
    xy = np.array([[-0.5, 0.0], [-0.3, 0.5], [1.0, 0.0]])
    assert rear_clearance(xy, 0.165) == pytest.approx(0.335)
    assert rear_clearance(np.array([[1.0, 0.0]]), 0.165) == float('inf')


def test_controller_params_refuse_a_follow_distance_under_0_3_m():
    pytest.importorskip('rospy')
    from warmup_project.controllers.base import COMMON_PARAMS
    from warmup_project.controllers.person_follow import PersonFollow
    from warmup_project.params import ParamError, read_params
    table = COMMON_PARAMS + PersonFollow.PARAMS
    p = read_params(table, {}.get, prefix='~')
    assert p.follow_m == 0.8 and p.method == 'tracker'
    with pytest.raises(ParamError, match='follow_m'):
        read_params(table, {'~follow_m': 0.2}.get, prefix='~')
    with pytest.raises(ParamError, match='method'):
        read_params(table, {'~method': 'magic'}.get, prefix='~')


# --- the real recordings ------------------------------------------------------------------

def bags_dir():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.environ.get('WARMUP_BAGS', os.path.join(root, '..', 'shared', 'bags'))


def read_bag(name):
    """[(time s, Scan, odom Pose2D or None)] of a recording's /scan, with the latest /odom."""
    rosbag = pytest.importorskip('rosbag')
    path = os.path.join(bags_dir(), name)
    if not os.path.exists(path):
        pytest.skip('recording %s not found (set WARMUP_BAGS to the bags folder)' % path)
    from warmup_project.geometry import yaw_from_quaternion
    out, pose = [], None
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=['/scan', '/odom']):
            if topic == '/odom':
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                pose = Pose2D(p.x, p.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))
            else:
                out.append((msg.header.stamp.to_sec(), neato.scan_from_msg(msg), pose))
    return out


def run_tracker(scans, **kwargs):
    tracker = P.PersonTracker(**kwargs)
    return [(t, tracker.update(s.xy, t, pose)) for t, s, pose in scans]


def test_follow_recording_2017_person_tracked_steadily():
    scans = read_bag('person_follow_2017-02-04.bag')
    track = run_tracker(scans)
    est = [e for _, e in track if e is not None]
    assert len(est) >= 0.8 * len(track)
    ranges = [e.range_m for e in est]
    bearings = [e.bearing_rad for e in est]
    assert abs(np.median(ranges) - 1.3) <= 0.2
    assert np.all(np.abs(bearings) <= math.radians(60))
    jumps = sum(1 for (_, a), (_, b) in zip(track, track[1:])
                if a is not None and b is not None and math.hypot(a.x_m - b.x_m,
                                                                  a.y_m - b.y_m) > 0.3)
    assert jumps <= 5


def test_follow_recording_2018_with_bumps_runs_through():
    scans = read_bag('person_follow_bumps_2018-09-17.bag')
    track = run_tracker(scans)
    assert len(track) == len(scans)
    assert any(e is not None for _, e in track)


def test_static_robot_recording_track_follows_the_walking_person():
    scans = read_bag('person_walk_static_robot_2017-01-30.bag')
    t0 = scans[0][0]
    # the scene without the person: the first 2 s, before anyone walks in
    background = np.vstack([s.xy for t, s, _ in scans if t - t0 < 2.0])
    # the person walks round the robot, close to it: a track may start on any side
    track = run_tracker(scans, acquire_bearing_rad=math.pi)
    in_walk, near = 0, 0
    for (t, s, _), (_, est) in zip(scans, track):
        if t - t0 < 2.0:
            assert est is None                  # nobody there yet: no track
        if not 11.0 <= t - t0 <= 25.0:
            continue
        in_walk += 1
        if est is None or not est.seen:
            continue
        # the estimate is on something that is not part of the static scene: the person
        d_bg = np.min(np.hypot(*(s.xy[:, None, :] - background[None, :, :]).transpose(2, 0, 1)),
                      axis=1)
        moving = s.xy[d_bg > 0.1]
        assert len(moving) and np.min(np.hypot(*(moving - est.xy).T)) < 0.3
        near += 1
    assert near >= 0.15 * in_walk
    assert sum(1 for t, e in track if 11.0 <= t - t0 <= 25.0 and e is not None) >= 0.4 * in_walk


def test_a_long_outage_is_forgiven_only_up_to_outage_max_s():
    # after a long outage the person may be anywhere: the track is not carried on blindly
    rng = np.random.default_rng(5)
    tracker = P.PersonTracker()
    out = {}
    for k, t, pose, truth, xy in walk_scene(rng, 80, 0.0, lambda t: (1.0, 0.0),
                                            hidden=set(range(75, 80))):
        if 20 <= k < 75:                                    # 11 s without a scan
            continue
        out[k] = tracker.update(xy, t, pose)
    assert out[19] is not None
    assert out[75] is None                                  # lost on the first scan back


def test_the_first_track_is_the_person_in_front_not_a_passer_by_seen_better():
    # the person stands 1 m ahead, hidden by missing beams in two of the first scans; a
    # passer-by crosses 1.9 m off at -45 deg to 0 deg, seen in every scan: the follower
    # must take the one standing in front (it took the passer-by, confirmed first)
    rng = np.random.default_rng(4)
    tracker = P.PersonTracker()
    first = None
    for k in range(25):
        t = k * SCAN_DT
        circles = legs_of(1.4, -1.3 + 0.3 * t, math.pi / 2.0)
        if k not in (1, 2):
            circles = circles + legs_of(1.0, 0.0)
        est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.3)), t, ORIGIN)
        if est is not None and first is None:
            first = (est.x_m, est.y_m)
    assert first is not None and math.hypot(first[0] - 1.0, first[1]) < 0.3, first


def test_a_track_does_not_jump_to_furniture_at_the_edge_of_a_grown_gate():
    # a person stands still (as still as the furniture: both static in the memory) 0.7 m
    # from a box; then the missing beams hide them for most of a second: the track coasts,
    # its gate grows, and the box, static, must not continue it
    rng = np.random.default_rng(2)
    tracker = P.PersonTracker()
    box = (1.6, 0.45, 0.15)
    for k in range(40):
        t = k * SCAN_DT
        hidden = 25 <= k <= 28
        circles = [box] + ([] if hidden else legs_of(1.0, 0.0))
        est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.3)), t, ORIGIN)
        if k >= 15 and est is not None:
            assert math.hypot(est.x_m - 1.0, est.y_m) < 0.35, (k, est)


def test_a_person_standing_side_on_is_taken_not_the_drum_behind_them():
    # side on, one leg hides the other: a lone leg of about 4 returns at 1 m (half the 7
    # beams it subtends there). A drum 0.9 m behind them shows a well-seen arc. The person
    # in front must be the track (a lone leg needed 5 points at any range, and the drum
    # won: person_furniture_019, seed 3)
    rng = np.random.default_rng(6)
    tracker = P.PersonTracker()
    drum = (1.9, 0.3, 0.18)
    est = None
    for k in range(15):
        side_on = legs_of(1.0, 0.0, math.pi / 2.0)
        ranges = render(ORIGIN, side_on + [drum], room(), rng)
        keep = rng.random(len(ranges)) < 0.6           # cloth returns about half its beams
        est = tracker.update(scan_xy(np.where(keep, ranges, 0.0)), k * SCAN_DT, ORIGIN)
    assert est is not None and math.hypot(est.x_m - 1.0, est.y_m) < 0.3, est


def test_lone_leg_strength_asks_for_half_the_beams_a_leg_subtends():
    from warmup_project.perception import legs as L
    assert L.strong_leg_alone_points(0.4) == L.STRONG_LEG_ALONE_POINTS
    assert L.strong_leg_alone_points(1.0) == 4
    assert L.strong_leg_alone_points(4.0) == L.STRONG_LEG_ALONE_MIN_POINTS
    ranges = [L.strong_leg_alone_points(r) for r in np.linspace(0.2, 5.0, 50)]
    assert ranges == sorted(ranges, reverse=True)      # fewer further off, never more


def test_a_followed_persons_points_stay_out_of_the_background_while_the_track_coasts():
    # a scan in which the track goes unmatched (the person's points eaten by a wall fit, or
    # merged with a bag beside them) went into the background memory whole: the person, who
    # had stopped, turned static in it, the track, a person's, refused them and was lost
    # (person_furniture_002, seed 3)
    rng = np.random.default_rng(8)
    tracker = P.PersonTracker()
    for k, t, pose, truth, xy in walk_scene(rng, 20, 0.0, lambda t: (0.8 + 0.25 * t, 0.0)):
        tracker.update(xy, t, pose)
    assert tracker.track is not None and tracker.track.person
    tracker.track.matched = None                      # as in a scan it coasted through
    px = tracker.track.p
    xy = scan_xy(render(ORIGIN, legs_of(px[0], px[1]), room(), rng))
    tracker._remember(xy, ORIGIN, 20 * SCAN_DT)
    kept = tracker.background.ranges[-1]
    sensor = P.SENSOR_XY
    bearing = math.atan2(px[1] - sensor[1], px[0] - sensor[0])
    near = int(round(bearing / math.radians(1.0)))
    around = kept[[(near + d) % len(kept) for d in range(-8, 9)]]
    legs_at = math.hypot(px[0] - sensor[0], px[1] - sensor[1])
    assert not np.any((around > 0) & (around < legs_at + 0.5)), around   # only the wall
    assert np.count_nonzero(kept) > 100               # the room is remembered


def test_a_still_track_in_front_does_not_give_way_to_a_passer_by_further_off():
    # the person stands 0.9 m ahead from the start (as still as furniture: a static track);
    # a passer-by crosses 2.4 m off at 0.8 m/s, in the window for less than GIVE_WAY_HOLD_S
    # once ready: they are no person to swap to (person_distractor_005, seed 3)
    rng = np.random.default_rng(9)
    tracker = P.PersonTracker()
    for k in range(50):
        t = k * SCAN_DT
        passer = legs_of(2.4, 2.0 - 0.8 * t, -math.pi / 2.0)
        est = tracker.update(scan_xy(render(ORIGIN, legs_of(0.9, 0.0) + passer, room(),
                                            rng, 0.3)), t, ORIGIN)
        if k >= 10:
            assert est is not None and math.hypot(est.x_m - 0.9, est.y_m) < 0.3, (k, est)


@pytest.mark.parametrize('start, speed_mps, chair_until_s, by_s', [
    ((1.0, -0.25), -0.25, None, 4.6),   # beside the chair, walking off: at once
    ((1.3, -1.0), 0.25, 5.0, 9.0),      # across, just beyond it, from afar: after the hold
    ((2.2, -1.0), 0.25, 5.0, 9.0)])     # across, further off: after the hold
def test_a_track_on_furniture_gives_way_to_a_person_walking_past(start, speed_mps,
                                                                  chair_until_s, by_s):
    # the track starts on a chair-like pair of posts 0.8 m ahead; from 3 s a person walks
    # by: one first seen within FROM_AFAR_M of being as much in front as the chair, walking
    # off from beside it, takes over at once; one who walks in from further off once they
    # have been ready for GIVE_WAY_HOLD_S (a passer-by walking in from afar took the place
    # of a person standing still: person_distractor_074, seed 13; a margin alone kept the
    # chair for good: found in review)
    tracker = P.PersonTracker()
    chair = [(0.8, -0.12, 0.03), (0.8, 0.12, 0.03)]
    for seed in range(5):
        rng = np.random.default_rng(10 + seed)
        tracker.reset()
        est = truth = None
        for k in range(int(by_s / SCAN_DT) + 1):
            t = k * SCAN_DT
            circles = list(chair)
            if t >= 3.0:
                truth = (start[0], start[1] + speed_mps * (t - 3.0))
                circles += legs_of(truth[0], truth[1], math.pi / 2.0)
            est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.2)), t, ORIGIN)
            if chair_until_s is not None and t <= chair_until_s and k >= 10:
                assert est is not None and math.hypot(est.x_m - 0.8, est.y_m) < 0.3, (seed, t)
        assert est is not None and \
            math.hypot(est.x_m - truth[0], est.y_m - truth[1]) < 0.3, (seed, est)


def test_a_tentative_track_that_moved_claims_its_candidates_but_not_one_on_the_person():
    # the person unseen for a scan, the track took a passer-by's candidate that a tentative
    # track was following (person_distractor_003, seed 3); a tentative track on the
    # person's own other leg (a long stride) must not claim theirs
    from warmup_project.perception.person_tracker import _Track
    tracker = P.PersonTracker()
    tracker.track = _Track((1.0, 0.0), 0.0, P.PAIR, True)
    passer = _Track((1.6, -0.3), 0.0, P.PAIR, True, moving=True)
    passer.matches = tracker.confirm_scans
    stride = _Track((1.0, 0.35), 0.0, P.LEG, True, moving=True)
    stride.matches = tracker.confirm_scans
    tracker.tentative = [passer, stride]
    cands = [(None, np.array(z), False, True) for z in ((1.55, -0.3), (1.05, 0.3), (1.0, 0.05))]
    assert tracker._claimed(cands, 0.2) == {0}
    passer.moving_matches = 0                           # never seen moving: no claim
    assert tracker._claimed(cands, 0.2) == set()
    # ...unless it has walked: a passer-by walking straight at the robot is seldom seen
    # through, the beams beside hitting where they were a moment before
    # (person_distractor_026, seed 53)
    passer.moved = True
    assert tracker._claimed(cands, 0.2) == {0}


@pytest.mark.parametrize('seed', range(1, 6))
def test_a_person_unseen_for_two_scans_is_not_swapped_for_a_passer_by_who_stopped_beside(seed):
    # the person walks away seen side on (one leg hides the other); a passer-by walks up and
    # stops 0.65 m beside their way just before missing beams hide the person for two scans:
    # the grown gate reached the passer-by's leg and the track walked off with them
    # (person_distractor_011, seed 13)
    def passer(t):
        start, end, speed_mps, leave_s = (2.1, 1.65), (1.6, 0.65), 0.3, 1.1
        length = math.hypot(end[0] - start[0], end[1] - start[1])
        s = min(speed_mps * max(0.0, t - leave_s), length)
        heading = math.atan2(end[1] - start[1], end[0] - start[0])
        return start[0] + math.cos(heading) * s, start[1] + math.sin(heading) * s, heading
    rng = np.random.default_rng(seed)
    tracker = P.PersonTracker()
    hidden = {24, 25}
    for k in range(40):
        t = k * SCAN_DT
        person = (0.9 + 0.15 * t, 0.0)
        qx, qy, heading = passer(t)
        circles = ([] if k in hidden else legs_of(person[0], person[1], math.pi / 2)) + \
            legs_of(qx, qy, heading)
        est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng)), t, ORIGIN)
        if k >= 10:
            assert est is not None and \
                math.hypot(est.x_m - person[0], est.y_m - person[1]) < 0.3, (k, est)


@pytest.mark.parametrize('seed', range(1, 6))
def test_a_persons_own_leg_a_long_stride_off_is_never_another_walker(seed):
    # the person walks across the robot's view in long strides, each leg seen well (one leg
    # alone is also a cluster as wide as two legs close together can be): the leg the track
    # is not on lies 0.65 m off it, and must not be taken for a passer-by, who would then
    # keep the track off it (other_walkers.APART_WHOLE_M is for a track on both legs)
    stride_m, speed_mps = 0.65, 0.25
    rng = np.random.default_rng(seed)
    tracker = P.PersonTracker()
    for k in range(40):
        t = k * SCAN_DT
        cx, cy = 1.3, -0.8 + speed_mps * t
        # the legs apart along the way, swapping front and back every 0.8 s (one step)
        front = 1.0 if int(t / 0.8) % 2 else -1.0
        legs = [(cx, cy + front * stride_m / 2, LEG_R), (cx, cy - front * stride_m / 2, LEG_R)]
        est = tracker.update(scan_xy(render(ORIGIN, legs, room(), rng)), t, ORIGIN)
        assert len(tracker.others) == 0, (k, [w.xy for w in tracker.others.walkers])
        if k >= 10:
            assert est is not None and math.hypot(est.x_m - cx, est.y_m - cy) < 0.45, (k, est)


def test_a_passer_by_walking_in_from_afar_does_not_at_once_take_a_still_persons_place():
    # the person stands 0.8 m ahead from the start, tracked like furniture; a passer-by
    # walked in from 2.4 m off, came within GIVE_WAY_MARGIN_M of them and took their place
    # at once (person_distractor_074, seed 13). A person first seen beside the still track,
    # walking off from it, still takes its place at once; one from afar after the hold.
    from warmup_project.perception.person_tracker import (FROM_AFAR_M, GIVE_WAY_HOLD_S,
                                                          STATIC_RUN, _Track)
    tracker = P.PersonTracker()
    tracker.track = _Track((0.8, 0.0), 0.0, P.PAIR, True)
    tracker.track.static_run, tracker.track.static_since_s = STATIC_RUN, 0.0

    def walker(first_cost_m):
        t = _Track((1.5, 0.3), 1.0, P.PAIR, True, moving=True, first_cost=first_cost_m)
        t.moved, t.ready_s = True, 1.0
        return t
    from_beside, from_afar = walker(0.8 + 0.2), walker(0.8 + FROM_AFAR_M + 0.5)
    assert tracker._takes_over(from_beside, ORIGIN, 1.2)
    assert not tracker._takes_over(from_afar, ORIGIN, 1.2)
    assert tracker._takes_over(from_afar, ORIGIN, 1.0 + GIVE_WAY_HOLD_S)


def test_a_track_on_furniture_gives_way_to_a_person_walking_off_beside_the_robot():
    # the person stands 0.9 m off at 75 deg, outside the 45 deg window where a track may
    # start, and a chair stands 0.8 m dead ahead: the chair is taken. From 2 s the person
    # walks away along the robot's side. They must be found there: the robot faces the
    # chair, and a person beside it was never looked for (person_furniture_040, seed 13)
    tracker = P.PersonTracker(acquire_bearing_rad=math.radians(45.0), acquire_range_m=2.0)
    chair = [(0.8, -0.12, 0.03), (0.8, 0.12, 0.03)]
    start = (0.9 * math.cos(math.radians(75.0)), 0.9 * math.sin(math.radians(75.0)))
    for seed in range(5):
        rng = np.random.default_rng(30 + seed)
        tracker.reset()
        est = truth = None
        for k in range(int(9.0 / SCAN_DT) + 1):
            t = k * SCAN_DT
            truth = (start[0], start[1] + 0.2 * max(0.0, t - 2.0))
            circles = chair + legs_of(truth[0], truth[1], math.pi / 2.0)
            est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.2)), t, ORIGIN)
        assert est is not None and \
            math.hypot(est.x_m - truth[0], est.y_m - truth[1]) < 0.3, (seed, est, truth)


def test_furniture_beside_the_robot_does_not_take_a_still_persons_place():
    # the person stands 0.9 m ahead (a still track); a chair beside the robot at 70 deg is
    # seen only in every other scan (a dark one: the beams went through to the wall in the
    # scans between, so the memory calls it moving), though it never moves. Outside the
    # window, only a tentative track that has moved takes a still one's place (a chair so
    # seen beside a robot backing off took the person's place: person_furniture_078, seed 13)
    tracker = P.PersonTracker(acquire_bearing_rad=math.radians(45.0), acquire_range_m=2.0)
    rng = np.random.default_rng(40)
    chair = [(0.28, 0.8, 0.04), (0.42, 0.76, 0.04)]
    for k in range(50):
        t = k * SCAN_DT
        circles = legs_of(0.9, 0.0) + (chair if k % 2 else [])
        est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.2)), t, ORIGIN)
        if k >= 10:
            assert est is not None and abs(est.y_m) < 0.3, (k, est)


DRUM = (1.9, -0.4, 0.18)            # a round table or a bin, 1.9 m off: seen well


def _person_before_drum(rng, keep):
    """A scan of a person standing 1 m ahead and DRUM, with only the person's beams that
    keep(their beam indices) returns."""
    full = render(ORIGIN, legs_of(1.0, 0.0) + [DRUM], room(), rng)
    bare = render(ORIGIN, [DRUM], room(), rng, noise_m=0.0)
    person = np.flatnonzero(np.abs(full - bare) > 0.05)
    ranges = full.copy()
    ranges[np.setdiff1d(person, keep(person))] = 0.0
    return scan_xy(ranges)


# each beam's direction in base_link (the laser faces backwards: LASER_YAW_RAD)
BEAM_RAD = neato.SCAN_ANGLE_MIN_RAD + neato.SCAN_INCREMENT_RAD * np.arange(neato.SCAN_BEAMS) + \
    neato.LASER_YAW_RAD


def _three_after_one_good_scan(rng, k, beams):
    if k < 3:
        return beams[:0]                                # unseen at first,
    if k == 3:
        return beams                                    # seen well once,
    return rng.choice(beams, size=min(3, len(beams)), replace=False)   # then 3 returns


def _a_point_a_leg(rng, k, beams):
    # where each beam crosses the line of the legs, 1 m ahead, from the laser's place
    lateral = neato.LASER_Y_M + (1.0 - neato.LASER_X_M) * np.tan(BEAM_RAD[beams])
    return [rng.choice(beams[np.abs(lateral - leg_y) < LEG_R])
            for leg_y in (LEG_SEP / 2.0, -LEG_SEP / 2.0)]


@pytest.mark.parametrize('shown', [_three_after_one_good_scan, _a_point_a_leg])
def test_a_person_in_front_seen_weakly_is_taken_not_a_drum_seen_well_further_off(shown):
    # the person stands 1 m ahead with most of their beams missing; the drum, 1.9 m off, is
    # seen well, and nothing moves.
    # _three_after_one_good_scan: the drum is ready first and taken; the person, seen
    # steadily, becomes ready later and, still and more in front, takes its place
    # (person_furniture_047, seed 19: the robot drove at the drum and touched the person
    # beside its way).
    # _a_point_a_leg: never seen well, from the first scan (dark trousers miss the same beams
    # scan after scan): a leg of one point is no strong candidate, nor is a pair of them, and
    # only the drum started a track; the robot drove at it past the person
    # (person_furniture_159, seed 13: it touched them as they set off)
    tracker = P.PersonTracker()
    for seed in range(5):
        rng = np.random.default_rng(50 + seed)
        tracker.reset()
        est = None
        for k in range(20):
            xy = _person_before_drum(rng, lambda beams: shown(rng, k, beams))
            est = tracker.update(xy, k * SCAN_DT, ORIGIN)
        assert est is not None and math.hypot(est.x_m - 1.0, est.y_m) < 0.3, (seed, est)


def test_a_thing_seen_weakly_in_front_does_not_hold_back_a_walker_seen_well():
    # a thin post 0.63 m off (29 deg) shows a point a scan; the person walks across 1.2 m
    # ahead, seen well. The post may start a tentative track (more in front than the
    # walker), but the walker, ready after confirm_scans scans, is reported at once, not
    # HOLD_S later (after each square of the state machine the person was found a second late)
    tracker = P.PersonTracker()
    post = (0.55, 0.3, 0.01)
    for seed in range(5):
        rng = np.random.default_rng(90 + seed)
        tracker.reset()
        weak_started = False
        for k in range(15):
            y = -0.3 + 0.06 * k                         # 0.3 m/s across
            est = tracker.update(scan_xy(render(ORIGIN, legs_of(1.2, y, math.pi / 2.0) + [post],
                                                room(), rng)), k * SCAN_DT, ORIGIN)
            weak_started |= any(not t.seen_well for t in tracker.tentative)
            if k >= tracker.confirm_scans:
                assert est is not None and math.hypot(est.x_m - 1.2, est.y_m - y) < 0.3, \
                    (seed, k, est)
        assert weak_started, seed                       # the post did start one


def _across(seed, post=None, stride_m=0.58, period_s=2.0):
    """A walker crossing 1 m ahead at 0.25 m/s, the legs along the way apart by up to stride_m
    (a lone leg each beyond PAIR_MAX_M), or with post (x, y), one leg hidden: the errors of
    the estimate (update's, and predict's half a scan later) from the person's centre in the
    scans after 2 s with the legs beyond PAIR_MAX_M apart (or, with the post, with the leg
    0.5 to 0.65 m from it)."""
    rng = np.random.default_rng(seed)
    tracker = P.PersonTracker()
    errors = []
    for k in range(40):
        t = k * SCAN_DT
        cy = -0.5 + 0.25 * t
        apart = stride_m * abs(math.sin(math.pi * t / period_s))
        if post is None:
            circles = [(1.0, cy - apart / 2, LEG_R), (1.0, cy + apart / 2, LEG_R)]
            scored = apart > P.PAIR_MAX_M
        else:
            circles = [(1.0, cy, LEG_R), (post[0], post[1], LEG_R)]
            scored = 0.5 < math.hypot(post[0] - 1.0, post[1] - cy) < 0.65
        est = tracker.update(scan_xy(render(ORIGIN, circles, room(), rng, 0.0)), t, ORIGIN)
        if t >= 2.0 and scored:
            assert est is not None, (seed, k)
            errors.append(math.hypot(est.x_m - 1.0, est.y_m - cy))
            # the follower's person between scans (predict) is the same person
            half = tracker.predict(t + SCAN_DT / 2, ORIGIN)
            cy_half = cy + 0.25 * SCAN_DT / 2
            errors.append(math.hypot(half.x_m - 1.0, half.y_m - cy_half))
    return errors


def test_a_long_stride_is_reported_at_the_persons_centre_not_on_a_leg():
    # a long stride puts the legs more than PAIR_MAX_M apart: two lone legs, and the track
    # keeps to one of them, 0.27 m or more from the person's centre, at the edge of what a
    # follower (or a reference) calls the person (person_follow_bumps_2018-09-17, 7.25 s
    # and 19.70 s: legs 0.52 to 0.55 m apart)
    for seed in range(3):
        errors = _across(seed)
        assert len(errors) >= 12 and np.median(errors) < 0.15, (seed, np.round(errors, 2))


def test_a_post_a_stride_from_a_walkers_leg_does_not_pull_the_estimate():
    # the other lone leg must be moving: a post (static) a stride from the walker's one
    # seen leg is no leg of theirs (pulled halfway, the estimate would be 0.25 m or more off)
    for seed in range(3):
        errors = _across(seed, post=(1.55, 0.0))
        assert len(errors) >= 6 and max(errors) < 0.2, (seed, np.round(errors, 2))


def test_a_pair_of_the_persons_leg_and_a_passer_bys_leg_does_not_continue_the_track():
    # the person, seen as their near leg, walks 0.4 m beside a passer-by who has walked (a
    # walker that counts): the person's leg and the passer-by's near leg pair up, the pair
    # nearer the prediction than the leg with its lone-leg penalty; the track takes the leg
    # (it took the pair, and then the passer-by: person_distractor_123, seed 113)
    from warmup_project.perception.legs import Candidate
    from warmup_project.perception.other_walkers import _Walker
    from warmup_project.perception.person_tracker import _Track
    tracker = P.PersonTracker()
    tracker.track = _Track((1.0, 0.0), 0.0, P.LEG, True)
    tracker.last_pose = tuple(ORIGIN)
    walker = _Walker((0.95, 0.38), 0.0)
    walker.counts = True
    tracker.others.walkers = [walker]
    person_leg, their_leg = (1.05, -0.05), (0.95, 0.35)
    points = np.array([person_leg, their_leg])
    leg = Candidate(person_leg[0], person_leg[1], P.LEG, 0.1, 5, True, points[:1])
    across = Candidate(1.0, 0.15, P.PAIR, 0.5, 10, True, points, (person_leg, their_leg))
    cands = [(c, np.array([c.x_m, c.y_m]), False, True) for c in (across, leg)]
    assert tracker._step(tracker.track, cands, SCAN_DT, SCAN_DT, set())
    assert tracker.track.matched == 1
