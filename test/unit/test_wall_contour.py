"""The contour follower (control/wall_contour.py): the command on synthetic surfaces, and a
closed loop round rooms with inside, outside and acute corners and an obstacle near a wall,
judged as the scorer judges (the distance to the nearest surface)."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.wall_contour import ContourFollower, surface_foot
from warmup_project.geometry import Pose2D, to_local_array
from warmup_project.score_path import nearest_surface
from warmup_project.world_geometry import World

LEFT, RIGHT = 1.0, -1.0
LAP_S = 100.0           # once round each room at 0.2 m/s
SPEED_MPS = 0.2
BEAMS = np.radians(np.arange(360.0))


def follower(side, distance_m=0.5, **kwargs):
    return ContourFollower(side, distance_m, SPEED_MPS, max_dist_error_m=0.25,
                           slow_angle_rad=math.radians(60.0), min_speed_fraction=0.25,
                           max_range_m=3.0, **kwargs)


def wall_points(y_m, x0=-2.0, x1=2.0, step_m=0.02):
    xs = np.arange(x0, x1, step_m)
    return np.column_stack((xs, np.full(len(xs), y_m)))


def front_wall(x_m, y0=-1.0, y1=0.5, step_m=0.02):
    ys = np.arange(y0, y1, step_m)
    return np.column_stack((np.full(len(ys), x_m), ys))


def test_parallel_at_the_distance_drives_straight():
    got = follower(LEFT).compute(wall_points(0.5))
    assert got.v == pytest.approx(SPEED_MPS)
    assert abs(got.w) < 1e-6
    assert got.foot_xy == pytest.approx((0.0, 0.5), abs=1e-6)
    assert got.on_line


@pytest.mark.parametrize('side, wall_y, turn_sign', [
    (LEFT, 0.7, 1.0), (LEFT, 0.35, -1.0), (RIGHT, -0.7, -1.0), (RIGHT, -0.35, 1.0)])
def test_too_far_turns_toward_and_too_near_away(side, wall_y, turn_sign):
    got = follower(side).compute(wall_points(wall_y))
    assert got.w * turn_sign > 0.05


def test_a_far_wall_is_approached_at_a_bounded_angle():
    far = follower(LEFT).compute(wall_points(2.5))
    near = follower(LEFT).compute(wall_points(0.9))
    assert far.w == pytest.approx(near.w, rel=0.05)      # the error is clamped


def test_a_wall_ahead_is_driven_to_then_turned_from_on_the_spot():
    side_wall = wall_points(0.5, -2.0, 0.8)
    f = follower(LEFT)
    before = f.compute(np.vstack((side_wall, front_wall(0.8))))
    assert before.carrot_xy == pytest.approx((0.3, 0.0), abs=0.01)    # on to the corner
    assert before.v == pytest.approx(SPEED_MPS) and abs(before.w) < 0.05
    at = f.compute(np.vstack((wall_points(0.5, -2.0, 0.45), front_wall(0.45))))
    assert at.v == 0.0 and at.w < -0.5      # turns right on the spot, away from the left wall


def test_nothing_in_range_gives_none_and_bad_values_are_ignored():
    f = follower(LEFT)
    assert f.compute(np.zeros((0, 2))) is None
    assert f.compute([[np.nan, np.inf], [5.0, 5.0]]) is None
    mixed = np.vstack((wall_points(0.5), [[np.nan, 0.1], [np.inf, -np.inf]]))
    assert abs(f.compute(mixed).w) < 1e-6


def test_a_bad_side_is_refused():
    with pytest.raises(ValueError):
        follower(0.0)


def test_the_foot_is_the_perpendicular_on_a_wall_and_the_point_at_a_corner():
    foot, on_line = surface_foot(wall_points(0.5, -1.0, 1.0), np.zeros(2))
    assert on_line and foot == pytest.approx((0.0, 0.5), abs=1e-6)
    corner = np.vstack((wall_points(0.5, -1.0, 0.3),
                        np.column_stack((np.full(30, 0.3), np.linspace(0.5, 1.1, 30)))))
    foot, on_line = surface_foot(corner, np.array([0.6, 0.2]))
    assert not on_line and foot == pytest.approx((0.3, 0.5), abs=0.02)


# --- closed loop ---------------------------------------------------------------------------

def scan_points(world, pose, rng, keep_share=0.5):
    """The returns of one scan from pose (a Pose2D in the world) in base_link, with 2 mm
    range noise and half the beams missing in runs, as a Neato's."""
    ranges, _ = world.cast_rays(pose.x, pose.y, BEAMS + pose.yaw)
    ranges = ranges + rng.normal(0.0, 0.002, len(ranges))
    keep = np.repeat(rng.random(len(ranges) // 10 + 1) < keep_share, 10)[:len(ranges)]
    ok = keep & np.isfinite(ranges) & (ranges < neato.SCAN_RANGE_MAX_M)
    world_xy = np.column_stack((pose.x + ranges[ok] * np.cos(BEAMS[ok] + pose.yaw),
                                pose.y + ranges[ok] * np.sin(BEAMS[ok] + pose.yaw)))
    return to_local_array(pose, world_xy)


def closed_loop(world, side, distance_m, duration_s=LAP_S, dt_s=0.1, seed=0):
    rng = np.random.default_rng(seed)
    f = follower(side, distance_m)
    pose = world.robot_start
    path = []
    for _ in range(int(duration_s / dt_s)):
        got = f.compute(scan_points(world, pose, rng))
        v, w = (got.v, got.w) if got is not None else (SPEED_MPS, 0.0)
        w = max(-neato.MAX_ANGULAR_RADPS, min(neato.MAX_ANGULAR_RADPS, w))
        yaw = pose.yaw + w * dt_s
        pose = Pose2D(pose.x + v * dt_s * math.cos(yaw), pose.y + v * dt_s * math.sin(yaw), yaw)
        path.append((pose.x, pose.y, v, w))
    return np.array(path)


def room(vertices, start, obstacles=()):
    segs = [vertices[i] + vertices[(i + 1) % len(vertices)] for i in range(len(vertices))]
    return World(segments=segs, obstacles=obstacles, robot_start=Pose2D(*start))


# an L-shaped room: five inside corners and one outside corner (the re-entrant one)
L_ROOM = [(0.0, 0.0), (5.0, 0.0), (5.0, 2.0), (2.5, 2.0), (2.5, 4.0), (0.0, 4.0)]
# a room with an acute (55 deg) inside corner
ACUTE = [(0.0, 0.0), (5.0, 0.0), (1.0, 2.5), (0.0, 2.5)]
# a triangle with a sharp (25 deg) inside corner at (6, 0)
SHARP = [(0.0, 0.0), (6.0, 0.0), (0.0, 6.0 * math.tan(math.radians(25.0)))]


@pytest.mark.parametrize('vertices, start, side, distance_m, obstacles', [
    (L_ROOM, (2.0, 0.5, math.pi), LEFT, 0.5, ()),
    (L_ROOM, (2.0, 0.4, 0.0), RIGHT, 0.4, ()),
    (ACUTE, (1.0, 0.6, 0.0), RIGHT, 0.6, ()),
    (L_ROOM, (1.0, 0.5, 0.0), RIGHT, 0.5, [(3.0, 0.35, 0.1)]),   # 0.25 m off the wall:
])                                                                # no way between
def test_round_a_room_without_touching_and_in_the_band(vertices, start, side, distance_m,
                                                       obstacles):
    world = room(vertices, start, obstacles)
    path = closed_loop(world, side, distance_m)
    dist, _ = nearest_surface(path[:, 0], path[:, 1], world.segments, world.obstacles)
    assert dist.min() > neato.ROBOT_RADIUS_M + 0.03                 # never touches
    for seg in world.segments:                                      # round the whole room
        along, _ = nearest_surface(path[:, 0], path[:, 1], seg.reshape(1, 4), None)
        assert along.min() <= distance_m + 0.1, seg
    straight = np.abs(path[:, 3]) < 0.05
    straight[:100] = False                                          # settled after 10 s
    assert straight.sum() > 100
    assert np.mean(np.abs(dist[straight] - distance_m) <= 0.05) >= 0.95



def test_in_a_channel_the_surface_followed_wins_over_one_as_near_across():
    # following on the right in the channel between a post (on the right) and the wall it
    # came along (across, behind on the left), both about as near: the post is the surface
    # (taking the wall across turned the robot to and fro on the spot: wall_rooms_100)
    b_wall, b_post = math.radians(107.0), math.radians(-77.0)
    t = np.linspace(-0.5, 0.5, 51)
    wall = np.column_stack((0.376 * math.cos(b_wall) - t * math.sin(b_wall),
                            0.376 * math.sin(b_wall) + t * math.cos(b_wall)))
    centre = (0.40 + 0.117) * np.array([math.cos(b_post), math.sin(b_post)])
    a = b_post + math.pi + np.linspace(-1.2, 1.2, 25)
    post = centre + 0.117 * np.column_stack((np.cos(a), np.sin(a)))
    pts = np.vstack((wall, post))
    foot, _ = surface_foot(pts, np.zeros(2), side_sign=RIGHT, tie_m=0.03)
    assert math.hypot(*(foot - centre)) == pytest.approx(0.117, abs=0.01)
    # with nothing on the side followed as near, the surface across is the nearest
    foot, _ = surface_foot(wall, np.zeros(2), side_sign=RIGHT, tie_m=0.03)
    assert math.hypot(*foot) == pytest.approx(0.376, abs=0.01)


def _post(centre, radius_m, n=25):
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    return np.asarray(centre) + radius_m * np.column_stack((np.cos(a), np.sin(a)))


def test_a_wall_across_reaching_round_ahead_is_not_the_surface_followed():
    # following a post on the right out of a pocket, the wall it came along lies across on
    # the left (its foot 79 degrees round), as near as the post; its stretch ahead, 59
    # degrees round, is no surface on the side followed (taking it turned the robot round
    # and back into the pocket for good: wall_rooms_010, seed 113)
    b_wall = math.radians(79.0)
    t = np.linspace(-0.35, 0.6, 48)
    wall = np.column_stack((0.417 * math.cos(b_wall) + t * math.sin(b_wall),
                            0.417 * math.sin(b_wall) - t * math.cos(b_wall)))
    b_post = math.radians(-115.0)
    centre = (0.450 + 0.117) * np.array([math.cos(b_post), math.sin(b_post)])
    pts = np.vstack((wall, _post(centre, 0.117)))
    foot, _ = surface_foot(pts, np.zeros(2), side_sign=RIGHT, tie_m=0.03)
    assert math.hypot(*(foot - centre)) == pytest.approx(0.117, abs=0.01)


def test_round_a_post_in_a_channel_the_carrot_stays_on_the_post():
    # round a post on the right (r 0.117 m, at 0.364 m), a wall on the left 0.12 m beyond
    # the post's level set: a step of the lookahead along the tangent comes nearer the
    # wall, and the carrot on the wall's level set took the robot the wrong way round
    # the wall; in short steps, and on the side followed, it stays on the post's
    distance_m, radius_m, channel_m = 0.364, 0.117, 0.124
    out_m = 0.06                                   # the robot a little off the level set
    centre = np.array([0.0, -(radius_m + distance_m + out_m)])
    wall_y = radius_m + 2 * distance_m + channel_m + centre[1]
    pts = np.vstack((wall_points(wall_y, -1.0, 1.0), _post(centre, radius_m, 60)))
    got = follower(RIGHT, distance_m).compute(pts)
    assert math.hypot(*(np.asarray(got.carrot_xy) - centre)) - radius_m == pytest.approx(
        distance_m, abs=0.02)
    assert got.w < 0.0                             # round the post, not off to the wall


@pytest.mark.parametrize('distance_m', [0.4, 0.5])
def test_into_a_sharp_corner_the_robot_keeps_its_distance(distance_m):
    # the second wall of a 25 degree corner has its foot 65 degrees round the far side: it
    # is the wall ahead, not a wall across (taken for one, the robot came 4 cm nearer)
    world = room(SHARP, (1.0, distance_m, 0.0))
    path = closed_loop(world, RIGHT, distance_m, duration_s=40.0)
    dist, _ = nearest_surface(path[:, 0], path[:, 1], world.segments, world.obstacles)
    assert dist[50:].min() > distance_m - 0.05
