"""Property tests (hypothesis) of every control law and perception step (issue 6, fuzzing).

For any input, finite or not, each pure step either gives a finite result within the robot's
limits (and the law's own), or refuses with the exception its docstring names. The scan and
bump readers are fuzzed in test_neato.py, the command watchdog in test_guard.py; here the
floors above them: control/{square, wall_law, person_law, field_law}.py and
perception/{wall, person, field}.py, fed both raw numbers and whole LaserScans through the
one scan reader, as the controllers feed them.

Refusals allowed, by step:
  SquareSequencer()          a bad config: ValueError (the node's params are checked first)
  PersonLaw()                follow_m under 0.3 m: ValueError
  WallFollowMachine()        side_sign not +-1: ValueError
  ContourFollower()          side_sign not +-1: ValueError
  everything else            none: non-finite input gives a stop or "nothing seen"
Known and accepted: WallLaw and WallFollowMachine do not cap their turn rate at the robot's
limit (WallFollow's publish() does, through neato.clamp_twist); WallLaw gives a non-finite
command for non-finite input (publish() turns it into a stop).
"""
import math
from types import SimpleNamespace

import numpy as np
from hypothesis import HealthCheck, assume, given, settings, strategies as st

from warmup_project import neato
from warmup_project.control import (arc_clearance, bump_reaction, clearance, field_law,
                                     field_navigator, person_law, square, wall_contour, wall_law)
from warmup_project.geometry import Pose2D
from warmup_project.perception import field, person, scan_memory, wall

EXAMPLES = 150
SETTINGS = settings(max_examples=EXAMPLES, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
SLACK = 1e-9

any_float = st.floats(allow_nan=True, allow_infinity=True)
finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
coord = st.floats(min_value=-20.0, max_value=20.0, allow_nan=False, allow_infinity=False)
angle = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False, allow_infinity=False)
small_pos = st.floats(min_value=0.0, max_value=10.0, allow_nan=False, allow_infinity=False)
poses = st.tuples(coord, coord, angle)
points = st.lists(st.tuples(st.floats(-6.0, 6.0), st.floats(-6.0, 6.0)), max_size=120)


def make_scan(seed, beams, missing, nan_share, inf_share, wall_m, wall_dir_rad, junk_share):
    """A scan of `beams` ranges over the full turn: a wall (a line wall_m away) or random
    returns, then missing beams (0.0), NaN, inf and out-of-range junk mixed in."""
    rng = np.random.default_rng(seed)
    bearings = np.arange(beams) * 2.0 * math.pi / max(beams - 1, 1) - math.pi
    if wall_m is not None:
        c = np.cos(bearings - wall_dir_rad)
        with np.errstate(divide='ignore'):
            r = np.where(c > 0.05, wall_m / c, 0.0)
        r = np.where(r > neato.SCAN_RANGE_MAX_M, 0.0, r)
    else:
        r = rng.uniform(0.2, 5.0, beams)
    r = r + rng.normal(0.0, 0.005, beams)
    for share, value in ((missing, 0.0), (nan_share, math.nan), (inf_share, math.inf)):
        r[rng.random(beams) < share] = value
    junk = rng.random(beams) < junk_share
    r[junk] = rng.uniform(-10.0, 100.0, junk.sum())
    return r.tolist()


def scan_strategy(beams):
    return st.builds(make_scan, st.integers(0, 2 ** 32 - 1), beams, st.floats(0.0, 1.0),
                     st.sampled_from((0.0, 0.05, 0.5, 1.0)), st.sampled_from((0.0, 0.05, 0.5, 1.0)),
                     st.one_of(st.none(), st.floats(0.1, 3.0)), st.floats(-math.pi, math.pi),
                     st.sampled_from((0.0, 0.01, 0.2)))


# a Neato scan: 361 ranges, each a return, 0.0, NaN, inf or anything out of range
scans = scan_strategy(st.just(neato.SCAN_BEAMS))
# a scan of any make: 1 to 400 beams
short_scans = scan_strategy(st.integers(1, 400))


def scan_xy(ranges, increment_rad=neato.SCAN_INCREMENT_RAD):
    return neato.scan_to_points(ranges, neato.SCAN_ANGLE_MIN_RAD, increment_rad).xy


def assert_command(v, w, max_v=neato.MAX_LINEAR_MPS, max_w=neato.MAX_ANGULAR_RADPS,
                   min_v=None):
    assert math.isfinite(v) and math.isfinite(w), (v, w)
    assert abs(v) <= max_v + SLACK, v
    assert abs(w) <= max_w + SLACK, w
    if min_v is not None:
        assert v >= min_v - SLACK, v


def _flatten(values):
    if isinstance(values, (list, tuple, np.ndarray)):
        for v in values:
            yield from _flatten(v)
    else:
        yield float(values)


def assert_finite_tuple(values):
    for x in _flatten(values):
        assert math.isfinite(x), values


# --- control/square.py --------------------------------------------------------------------

@SETTINGS
@given(st.lists(poses, min_size=1, max_size=60), st.sampled_from(tuple(square.TURN_SIGN)),
       st.floats(0.05, 5.0), st.integers(1, 8))
def test_square_sequencer_commands_are_bounded(path, turn, side_m, sides):
    config = square.SquareConfig(side_m=side_m, sides=sides, turn=turn)
    seq = square.SquareSequencer(config)
    for pose in path:
        state, v, w = seq.step(pose)
        assert state in square.STATES
        assert_command(v, w, config.linear_mps, config.angular_radps)


@SETTINGS
@given(poses, st.tuples(any_float, any_float, any_float))
def test_square_sequencer_stops_on_a_non_finite_pose(first, bad):
    assume(not all(math.isfinite(x) for x in bad))
    seq = square.SquareSequencer()
    seq.step(first)
    state = seq.state
    assert seq.step(bad) == (state, 0.0, 0.0)
    assert seq.state == state


@SETTINGS
@given(any_float, small_pos, small_pos, small_pos, small_pos)
def test_approach_speed_is_within_floor_and_top(remaining, top, floor, gain, decel):
    assume(math.isfinite(remaining) or remaining == math.inf)
    assume(floor <= top)
    v = square.approach_speed(remaining, top, floor, gain, decel)
    assert math.isfinite(v) and floor - SLACK <= v <= top + SLACK


# --- control/wall_law.py --------------------------------------------------------------------

@SETTINGS
@given(st.sampled_from((1.0, -1.0)), any_float, any_float, any_float)
def test_wall_law_any_input(side, distance_m, angle_rad, feedforward):
    """WallLaw does not clamp its turn rate (WallFollowMachine and the controller base do):
    finite in, finite out, the speed within the law's; non-finite in: no exception (the base
    turns a non-finite command into a stop, neato.clamp_twist)."""
    law = wall_law.WallLaw()
    v, w = law.compute(side, distance_m, angle_rad, feedforward)
    if all(math.isfinite(x) and abs(x) <= 1e6 for x in (distance_m, angle_rad, feedforward)):
        assert math.isfinite(v) and math.isfinite(w)
        assert 0.0 <= v <= law.linear_mps + SLACK


@SETTINGS
@given(st.sampled_from((1.0, -1.0)), st.tuples(st.floats(-6, 6), st.floats(-6, 6)))
def test_point_as_wall_is_finite(side, xy):
    d, a = wall_law.point_as_wall(side, xy)
    assert math.isfinite(d) and math.isfinite(a) and abs(a) <= math.pi + SLACK


@SETTINGS
@given(st.lists(st.tuples(poses, scans), min_size=1, max_size=12),
       st.sampled_from((1.0, -1.0)))
def test_wall_perception_and_machine_on_any_scans(steps, side):
    finder = wall.WallFinder()
    machine = wall_law.WallFollowMachine(side)
    sector = wall.SIDE_SECTORS[wall.LEFT if side > 0 else wall.RIGHT]
    for pose, ranges in steps:
        xy = scan_xy(ranges)
        estimate = finder.compute(xy, sector)
        if estimate is not None:
            assert_finite_tuple([estimate.distance_m, estimate.angle_rad])
            assert_finite_tuple([estimate.start_xy, estimate.end_xy, estimate.nearest_xy])
        ahead = wall.free_ahead_m(xy, neato.ROBOT_RADIUS_M, max_m=wall.DEFAULT_MAX_RANGE_M)
        assert math.isfinite(ahead) and ahead >= 0.0
        crossing = wall.line_crossing_ahead_m(estimate, neato.ROBOT_RADIUS_M, 0.5)
        assert crossing > 0.0
        v, w = machine.step(Pose2D(*pose), estimate, ahead,
                            estimate if math.isfinite(crossing) else None)
        # finite, the speed within the law's; the turn rate is not capped by the machine
        # (4.1 rad/s seen for a wall a few mm away): WallFollow's publish() clamps it
        assert math.isfinite(v) and math.isfinite(w), (v, w)
        assert abs(v) <= neato.MAX_LINEAR_MPS + SLACK
        assert_command(*neato.clamp_twist(v, w))


@SETTINGS
@given(st.lists(scans, min_size=1, max_size=6), st.sampled_from((1.0, -1.0)),
       st.floats(0.2, 1.2))
def test_contour_follower_on_any_scans(steps, side, distance_m):
    f = wall_contour.ContourFollower(side, distance_m, 0.2, 0.25, math.radians(60.0), 0.25,
                                     wall.DEFAULT_MAX_RANGE_M)
    for ranges in steps:
        got = f.compute(scan_xy(ranges))
        if got is None:
            continue                        # nothing in range: the controller drives on
        assert_finite_tuple([got.v, got.w, got.foot_xy, got.carrot_xy, got.distance_m])
        assert 0.0 <= got.v <= 0.2 + SLACK
        assert_command(*neato.clamp_twist(got.v, got.w))


@SETTINGS
@given(points, points, st.sampled_from((None,) + tuple(wall.SIDE_SECTORS.values())))
def test_wall_finder_on_any_points(xy, extra, sector):
    pts = np.array(xy + extra, dtype=float).reshape(-1, 2)
    if len(pts):
        pts[::7] = np.nan     # a caller passing non-finite points: dropped
    estimate = wall.WallFinder().compute(pts, sector)
    if estimate is not None:
        assert_finite_tuple([estimate.distance_m, estimate.angle_rad, estimate.start_xy,
                             estimate.end_xy, estimate.nearest_xy])


@SETTINGS
@given(points, poses, poses)
def test_reframe_points_is_finite(xy, seen_from, now_at):
    out = scan_memory.reframe_points(np.array(xy, dtype=float).reshape(-1, 2), seen_from, now_at)
    assert out.shape == (len(xy), 2)
    assert np.all(np.isfinite(out))


# --- control/arc_clearance.py ------------------------------------------------------------------

@SETTINGS
@given(points, any_float, any_float)
def test_arc_clearance_any_input(xy, linear_mps, angular_radps):
    guard = arc_clearance.ArcClearance()
    v, w = guard.compute(np.asarray(xy, dtype=float).reshape(-1, 2), linear_mps, angular_radps)
    assert math.isfinite(v) and math.isfinite(w)
    if math.isfinite(linear_mps) and math.isfinite(angular_radps) and linear_mps > 0.0:
        assert 0.0 <= v <= linear_mps + SLACK       # never faster, never backwards
        assert abs(w) <= max(abs(angular_radps), neato.MAX_ANGULAR_RADPS) + SLACK


# --- control/person_law.py, perception/person.py ---------------------------------------------

@SETTINGS
@given(any_float, any_float, any_float, any_float, st.floats(0.3, 3.0))
def test_person_law_any_input(range_m, bearing_rad, forward_mps, rear_m, follow_m):
    law = person_law.PersonLaw(follow_m=follow_m)
    v, w = law.compute(range_m, bearing_rad, forward_mps, rear_m)
    assert_command(v, w, law.max_linear_mps, law.max_angular_radps, min_v=-law.max_reverse_mps)


@SETTINGS
@given(st.floats(-5.0, 0.2999))
def test_person_law_refuses_a_follow_distance_under_the_laser(follow_m):
    try:
        person_law.PersonLaw(follow_m=follow_m)
    except ValueError:
        return
    raise AssertionError('follow_m %r accepted' % follow_m)


@SETTINGS
@given(points)
def test_rear_clearance(xy):
    c = clearance.rear_clearance(np.array(xy, dtype=float).reshape(-1, 2),
                                  neato.ROBOT_RADIUS_M)
    assert c == math.inf or (math.isfinite(c) and c >= 0.0)


def _assert_person(estimate):
    if estimate is None:
        return
    assert_finite_tuple([estimate.x_m, estimate.y_m, estimate.vx_mps, estimate.vy_mps,
                         estimate.unseen_s])
    assert estimate.unseen_s >= 0.0


@SETTINGS
@given(st.lists(st.tuples(scans, st.floats(-5.0, 5.0), poses), min_size=1, max_size=10),
       st.floats(0.0, 1000.0))
def test_person_tracker_and_baseline_on_any_scans(steps, t0):
    tracker, baseline = person.PersonTracker(), person.CentroidBaseline()
    law = person_law.PersonLaw()
    t = t0
    for ranges, dt, pose in steps:
        t += dt                       # time may go backwards
        xy = scan_xy(ranges)
        for est in (tracker.update(xy, t, Pose2D(*pose)), baseline.update(xy, t, Pose2D(*pose)),
                    tracker.predict(t + 0.1, Pose2D(*pose))):
            _assert_person(est)
            if est is not None:
                v, w = law.compute(est.range_m, est.bearing_rad)
                assert_command(v, w)


@SETTINGS
@given(short_scans, st.sampled_from((360, 36, 90)))
def test_person_detect_on_scans_of_any_length(ranges, beams):
    xy = scan_xy(ranges, 2.0 * math.pi / beams)
    for candidate in person.detect(xy):
        assert_finite_tuple([c for c in candidate if isinstance(c, (int, float))])


# --- control/field_law.py, perception/field.py ------------------------------------------------

@SETTINGS
@given(st.tuples(any_float, any_float), any_float, any_float)
def test_field_law_any_input(force, clearance_m, goal_m):
    law = field_law.FieldLaw()
    v, w = law.compute(force, clearance_m, goal_m)
    assert_command(v, w, law.cruise_mps, law.max_turn_radps, min_v=0.0)


@SETTINGS
@given(st.lists(st.tuples(st.floats(0.0, 100.0),
                          st.sampled_from([neato.Bump(*b) for b in
                                           np.ndindex(2, 2, 2, 2)])), max_size=10),
       st.floats(-5.0, 30.0), st.sampled_from((1, -1, 0)))
def test_bump_reaction_commands_are_bounded(triggers, query_s, free_side):
    r = bump_reaction.BumpReaction()
    for t, bump in sorted(triggers):
        r.trigger(t, neato.Bump(*[bool(x) for x in bump]), free_side)
        cmd = r.command(t + 0.1)
        if cmd is not None:
            assert_command(*cmd)
    cmd = r.command(query_s)
    if cmd is not None:
        assert_command(*cmd)


@SETTINGS
@given(st.lists(st.tuples(scans, st.tuples(st.floats(-10, 10), st.floats(-10, 10)),
                          st.floats(0.0, 0.5)), min_size=1, max_size=10),
       st.booleans())
def test_potential_field_navigator_on_any_scans(steps, improved):
    pf = field.PotentialField()
    nav = field_navigator.FieldNavigator(pf, improved=improved)
    law = field_law.FieldLaw()
    t = 0.0
    for ranges, goal, dt in steps:
        t += dt
        xy = scan_xy(ranges)
        forces = pf.compute(xy, goal)
        for vec in forces:
            assert_finite_tuple(vec)
        state = nav.update(t, xy, goal)
        assert_finite_tuple(state[0].total)
        clearance = field.clearance_ahead(xy, state[0].total) \
            if np.hypot(*state[0].total) > 0 else math.inf
        assert clearance >= 0.0
        v, w = law.compute(state[0].total, clearance, math.hypot(*goal))
        assert_command(v, w)


@SETTINGS
@given(points, st.tuples(st.floats(-10, 10), st.floats(-10, 10)))
def test_field_helpers_on_any_points(xy, direction):
    pts = np.array(xy, dtype=float).reshape(-1, 2)
    point, distance = field.nearest_point(pts)
    if point is None:
        assert distance == math.inf
    else:
        assert_finite_tuple([point, distance])
    side = field.free_side(pts, direction)
    assert side in (-1, 0, 1)
    assert field.clearance_ahead(pts, direction) >= 0.0


@SETTINGS
@given(st.lists(st.tuples(st.floats(-1.0, 5.0), poses, points), min_size=1, max_size=8),
       st.floats(0.0, 10.0), poses)
def test_scan_memory_points_are_finite(adds, now_s, pose):
    mem = scan_memory.ScanMemory()
    for stamp, at, xy in adds:
        mem.add(stamp, Pose2D(*at), np.array(xy, dtype=float).reshape(-1, 2))
    out = mem.points(now_s, Pose2D(*pose))
    assert np.all(np.isfinite(np.asarray(out, dtype=float)))


# --- a LaserScan of any make, through the reader, into each perception step --------------

@SETTINGS
@given(short_scans, st.floats(-4.0, 4.0), st.floats(0.001, 0.2), any_float, any_float)
def test_any_laserscan_through_every_perception_step(ranges, angle_min, increment, rmin, rmax):
    msg = SimpleNamespace(ranges=ranges, angle_min=angle_min, angle_increment=increment,
                          range_min=rmin, range_max=rmax)
    s = neato.scan_from_msg(msg)
    assert np.all(np.isfinite(s.xy))
    wall.WallFinder().compute(s.xy)
    _assert_person(person.PersonTracker().update(s.xy, 1.0))
    _assert_person(person.CentroidBaseline().update(s.xy, 1.0))
    assert_finite_tuple(field.PotentialField().compute(s.xy, (2.0, 0.0)).total)
