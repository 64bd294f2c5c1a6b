"""The walking person: its path, pauses, loop, and stopping against the robot."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import angle_diff
from warmup_project.sim.person import PASS_M, ROBOT_PATIENCE_S, Person
from warmup_project.sim.robot import Robot
from warmup_project.world import PersonConfig
from warmup_project.world_geometry import World

DT = 0.01
FAR = (100.0, 100.0)


def config(path, speed=0.2, loop=True, pauses=None):
    path = np.array(path, dtype=float)
    return PersonConfig(path, np.zeros(len(path)) if pauses is None else np.array(pauses),
                        speed, loop, 0.06, 0.25)


def walk(person, seconds, robot_xy=FAR):
    for _ in range(int(round(seconds / DT))):
        person.step(DT, robot_xy, neato.ROBOT_RADIUS_M)


def test_walks_at_its_speed_and_turns_at_waypoints():
    person = Person(config([[0, 0], [1, 0], [1, 1]], loop=False))
    walk(person, 7.5)      # 1.5 m at 0.2 m/s
    assert (person.x, person.y) == pytest.approx((1.0, 0.5))
    assert person.heading_rad == pytest.approx(math.pi / 2)
    walk(person, 10.0)
    assert (person.x, person.y) == pytest.approx((1.0, 1.0))    # stays at the last
    assert person.finished


def test_loops_back_to_the_first_waypoint():
    person = Person(config([[0, 0], [1, 0]], speed=0.5))
    walk(person, 3.0)      # 1.5 m: there and half-way back
    assert (person.x, person.y) == pytest.approx((0.5, 0.0))


def test_a_loop_shorter_than_a_millimetre_is_standing_still():
    """Round a loop of a hundredth of a micrometre at 1 m/s a tick would be millions of laps."""
    person = Person(config([[2.0, 0.0], [2.00000001, 0.0]], speed=1.0))
    assert person.finished
    walk(person, 0.05)
    assert (person.x, person.y) == (2.0, 0.0) and person.speed_mps == 0.0


def test_pauses_at_a_waypoint():
    person = Person(config([[0, 0], [1, 0], [2, 0]], speed=0.5, pauses=[0, 2.0, 0]))
    walk(person, 2.0)
    assert person.x == pytest.approx(1.0) and person.waiting
    walk(person, 1.0)
    assert person.x == pytest.approx(1.0)
    walk(person, 2.0)
    assert person.x == pytest.approx(1.5)


def test_legs_straddle_the_walking_direction():
    person = Person(config([[0, 0], [1, 0]]))
    legs = person.legs()
    assert legs[0][:2] == pytest.approx((0.0, 0.125))
    assert legs[1][:2] == pytest.approx((0.0, -0.125))


def test_stops_against_the_robot_and_the_switches_close():
    robot = Robot(World(), noise=False)
    person = Person(config([[2.0, 0.0], [-2.0, 0.0]], speed=0.25, loop=False))
    for _ in range(int(20.0 / DT)):
        person.step(DT, robot.pose[:2], robot.radius_m)
        robot.step(DT, person.legs())
    assert person.blocked
    gap = min(math.hypot(x, y) - r for x, y, r in person.legs()) - robot.radius_m
    assert 0.0 <= gap < 0.002
    assert robot.bump.left_front and robot.bump.right_front
    assert robot.pose[:2] == pytest.approx((0.0, 0.0))   # the person did not push the robot


def test_a_close_person_gives_as_many_returns_as_the_labelled_recordings():
    """The labelled person of ../shared/bags/labels at 0.3 to 0.6 m from the laser: 12 to 21
    returns within 0.3 m of the centre (median per recording; 10th to 90th pct 8 to 25)."""
    from warmup_project.geometry import Pose2D
    from warmup_project.sim.laser import Laser
    person = Person(config([[0.45, 0.0]], speed=0.0, loop=False))
    person.heading_rad = math.pi / 2            # side on to the robot: both legs in view
    laser = Laser(np.random.default_rng(2))
    counts = []
    for _ in range(60):
        ranges = laser.scan(World(), Pose2D(0.0, 0.0, 0.0), person.legs())
        points = neato.scan_to_points(ranges, neato.SCAN_ANGLE_MIN_RAD, neato.SCAN_INCREMENT_RAD)
        xy = points.xy
        counts.append(int(np.count_nonzero(np.hypot(xy[:, 0] - 0.45, xy[:, 1]) < 0.3)))
    assert 8 <= np.median(counts) <= 25
    assert min(counts) >= 1


def test_another_walker_stops_short_of_the_robot_and_of_the_person():
    # a passer-by walks straight at the robot, then at a standing person: they wait keep_m
    # short of either (two people in one place would be one cluster; a robot is not pushed)
    robot = Robot(World(), noise=False)
    keep = 0.2
    other = Person(config([[2.0, 0.0], [-2.0, 0.0]], speed=0.3, loop=False), keep_m=keep)
    for _ in range(int(20.0 / DT)):
        other.step(DT, robot.pose[:2], robot.radius_m)
        robot.step(DT, other.legs())
    gap = min(math.hypot(x, y) - r for x, y, r in other.legs()) - robot.radius_m
    assert other.blocked and keep - 0.002 <= gap <= keep + 0.002
    assert not any(robot.bump)
    standing = (0.0, 2.0, 0.185)            # the person, as a disc round their legs
    other = Person(config([[2.0, 2.0], [-2.0, 2.0]], speed=0.3, loop=False), keep_m=keep)
    for _ in range(int(20.0 / DT)):
        other.step(DT, FAR, robot.radius_m, [standing])
    gap = min(math.hypot(x - standing[0], y - standing[1]) - r
              for x, y, r in other.legs()) - standing[2]
    assert other.blocked and keep - 0.002 <= gap <= keep + 0.002


def test_the_worlds_other_walkers_are_seen_by_the_laser_and_not_the_person():
    from warmup_project.sim.core import SimCore
    from warmup_project.world import world_from_dict
    world = world_from_dict({
        'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
        'person': {'path': [[1.0, 0.0]], 'speed': 0.0},
        'others': [{'path': [[0.0, 1.5]], 'speed': 0.0}]})
    core = SimCore({'noise': False, 'seed': 1}, world)
    seen_left = 0
    for _ in range(100):
        for topic, msg in core.step():
            if topic == 'scan':
                ranges = np.array(msg.ranges)
                left = ranges[60:121]           # beams 60 to 120 deg: nothing else there
                seen_left += int(np.any((left > 1.2) & (left < 1.7)))
            if topic == 'sim/person':
                assert (msg.pose.position.x, msg.pose.position.y) == pytest.approx((1.0, 0.0))
    assert seen_left >= 3                       # its legs, 1.5 m to the left (90 deg)
    assert len(core.others) == 1 and (core.others[0].x, core.others[0].y) == (0.0, 1.5)


def test_a_walker_the_robot_came_too_near_to_walks_away():
    # the robot drives up behind a passer-by: too near, they still walk on, away from it
    other = Person(config([[0.0, 0.0], [3.0, 0.0]], speed=0.5, loop=False), keep_m=0.4)
    behind = (-0.45, 0.0)
    walk_with = lambda seconds: [other.step(DT, behind, neato.ROBOT_RADIUS_M)   # noqa: E731
                                 for _ in range(int(round(seconds / DT)))]
    walk_with(2.5)
    assert other.x == pytest.approx(1.25, abs=0.01)


def test_the_person_walks_round_a_passer_by_waiting_on_their_way():
    # a passer-by crossing the person's way waits for them (keep_m), on it: the person walks
    # round them, shoulder to shoulder, on to their last waypoint, and the passer-by then
    # walks on to theirs (walked into, the two were one cluster no tracker can part)
    from warmup_project.sim.core import SimCore
    from warmup_project.world import world_from_dict
    world = world_from_dict({
        'robot': {'x': -3.0, 'y': -3.0, 'yaw': 0.0},
        'person': {'path': [[0.0, 0.0], [3.0, 0.0]], 'speed': 0.25, 'loop': False},
        'others': [{'path': [[1.5, 1.2], [1.5, -2.0]], 'speed': 0.3, 'loop': False}]})
    core = SimCore({'noise': False, 'seed': 1}, world)
    other = core.others[0]
    closest, waited, turned, swing = math.inf, False, False, 0.0
    heading = core.person.heading_rad
    while core.now_s < 30.0:
        core.step(wanted=())
        closest = min(closest, math.hypot(other.x - core.person.x, other.y - core.person.y))
        waited = waited or other.blocked
        turned = turned or abs(core.person.y) > 0.05
        swing = max(swing, abs(angle_diff(core.person.heading_rad, heading)))
        heading = core.person.heading_rad
    assert waited and turned
    assert closest >= PASS_M - 1e-9
    assert swing < math.radians(5.0)      # from tick to tick: they walk round, they do not jitter
    assert (core.person.x, core.person.y) == pytest.approx((3.0, 0.0))
    assert (other.x, other.y) == pytest.approx((1.5, -2.0))


def test_a_waypoint_another_walker_stands_on_counts_as_reached_short_of_them():
    # someone stands 0.3 m from the person's next waypoint: the person stops short of them,
    # pauses there as at the waypoint, and walks on round them to the last one
    person = Person(config([[0, 0], [1, 0], [2, 0]], pauses=[0, 1.0, 0], loop=False))
    standing = [(1.0, 0.3)]
    closest, paused = math.inf, False
    for _ in range(int(20.0 / DT)):
        person.step(DT, FAR, neato.ROBOT_RADIUS_M, walkers=standing)
        closest = min(closest, math.hypot(person.x - 1.0, person.y - 0.3))
        paused = paused or person.waiting
    assert paused and closest >= PASS_M - 1e-9
    assert person.finished and (person.x, person.y) == pytest.approx((2.0, 0.0))


def test_a_passer_by_too_near_the_robot_does_not_step_away_into_the_person():
    # the robot came up behind a passer-by who stands too near the person ahead: a step
    # away from the robot would take them on into the person; each is judged on its own
    other = Person(config([[0.0, 0.0], [3.0, 0.0]], speed=0.3, loop=False), keep_m=0.4)
    person = (0.6, 0.0, 0.185)
    for _ in range(int(1.0 / DT)):
        other.step(DT, (-0.45, 0.0), neato.ROBOT_RADIUS_M, [person])
    assert other.blocked and (other.x, other.y) == (0.0, 0.0)


@pytest.mark.parametrize('speed', [0.13, 0.17, 0.19, 0.25])
def test_someone_just_past_a_corner_holds_no_one_up_there(speed):
    # a bystander just over PASS_M past a waypoint: the person reaches the waypoint, walks
    # round them and on to the last one (the step that reached the waypoint once kept it as
    # the target, and the person stood on it for ever)
    person = Person(config([[0, 0], [1, 0], [3, 0]], speed=speed, loop=False))
    standing = [(1.5005, 0.0)]
    for _ in range(int(40.0 / DT)):
        person.step(DT, FAR, neato.ROBOT_RADIUS_M, walkers=standing)
    assert person.finished and (person.x, person.y) == pytest.approx((3.0, 0.0))


def test_a_walker_by_a_far_waypoint_does_not_make_it_reached():
    # one walker in the way now, another by a waypoint 3 m on: that waypoint is walked to
    person = Person(config([[0, 0], [3, 0], [3, 3]], speed=0.25, loop=False))
    standing = [(0.45, 0.2), (3.0, 0.3)]
    reached_corner = False
    for _ in range(int(40.0 / DT)):
        person.step(DT, FAR, neato.ROBOT_RADIUS_M, walkers=standing)
        reached_corner = reached_corner or (person.target == 2 and person.x > 2.4)
    assert reached_corner


def _headings(person, seconds, robot_xy, walkers, dt=0.05):
    out = []
    for _ in range(int(round(seconds / dt))):
        person.step(dt, robot_xy, neato.ROBOT_RADIUS_M, walkers=walkers)
        out.append(person.heading_rad)
    return out


def test_a_robot_beside_the_way_round_is_passed_on_the_other_side_not_stepped_at():
    # the robot stands where the nearer way round someone comes to touch it: the person
    # turns to the other way round, once, and keeps to it (they once changed sides every
    # step, to and fro for ever)
    person = Person(config([[0, 0], [3, 0]], speed=0.25, loop=False))
    headings = _headings(person, 30.0, (0.3, -0.35), [(1.0, 0.05)])
    assert person.finished and (person.x, person.y) == pytest.approx((3.0, 0.0))
    turns = [abs(angle_diff(b, a)) for a, b in zip(headings, headings[1:])]
    assert sum(t > math.radians(45) for t in turns) <= 1


def test_someone_on_the_waypoint_itself_and_a_repeated_waypoint():
    # standing right on the waypoint: it counts as reached from the circle round them
    person = Person(config([[0, 0], [1, 0], [1, 2]], speed=0.25, loop=False))
    _headings(person, 30.0, FAR, [(1.0, 0.0)])
    assert person.finished and (person.x, person.y) == pytest.approx((1.0, 2.0))
    # a path that repeats a waypoint, someone just past it
    person = Person(config([[0, 0], [1, 0], [1, 0], [3, 0]], speed=0.25, loop=False))
    _headings(person, 30.0, FAR, [(1.51, 0.0)])
    assert person.finished and (person.x, person.y) == pytest.approx((3.0, 0.0))


def test_too_near_someone_the_person_walks_straight_on_away_from_them():
    person = Person(config([[0, 0], [3, 0]], speed=0.25, loop=False))
    _headings(person, 2.0, FAR, [(-0.3, 0.0)])
    assert person.x == pytest.approx(0.5, abs=0.01) and person.y == pytest.approx(0.0)


def test_the_person_walks_round_a_robot_standing_in_their_way():
    # a walker faster than the robot can back off, straight at it (a fast walker's path past
    # it): they step round it, PASS_M apart centre to centre, and never touch it (walking on
    # until a leg touched, they closed the switches in 6 of 200 fast scenes, seed 139)
    from warmup_project.sim.core import SimCore
    from warmup_project.world import world_from_dict
    world = world_from_dict({
        'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},      # facing them: the front switches
        'person': {'path': [[2.0, 0.02], [-2.0, 0.02]], 'speed': 0.45, 'loop': False}})
    core = SimCore({'noise': False, 'seed': 1}, world)
    closest, touched = math.inf, False
    while core.now_s < 20.0:
        core.step(wanted=())
        p = core.person
        closest = min(closest, math.hypot(p.x - core.robot.pose.x, p.y - core.robot.pose.y))
        touched = touched or bool(core.robot.contacts) or core.robot.bump.left_front or \
            core.robot.bump.right_front
    assert not touched
    assert closest >= PASS_M - 1e-6
    assert (core.person.x, core.person.y) == pytest.approx((-2.0, 0.02))


def test_a_follower_close_behind_does_not_hold_the_person_up_at_a_passer_by():
    # the robot 0.4 m behind (a follow_m the law allows), a passer-by standing on the way
    # ahead: the person walks round the passer-by, not round the robot behind them (walking
    # round the nearest, the robot, they waited for ever short of the passer-by)
    person = Person(config([[0.0, 0.0], [4.0, 0.0]], speed=0.25, loop=False))
    passer, closest = (2.0, 0.1), math.inf
    for _ in range(int(30.0 / DT)):
        behind = (person.x - 0.4 * math.cos(person.heading_rad),
                  person.y - 0.4 * math.sin(person.heading_rad))
        person.step(DT, behind, neato.ROBOT_RADIUS_M, walkers=[passer], round_robot=True)
        closest = min(closest, math.hypot(person.x - passer[0], person.y - passer[1]))
    assert (person.x, person.y) == pytest.approx((4.0, 0.0))
    assert closest >= PASS_M - 1e-6


def test_a_robot_passing_over_a_waypoint_is_waited_for_not_taken_for_it_reached():
    # the robot stands on the person's last waypoint, then drives off: the person waits near
    # it and walks on to the waypoint itself (taken for reached, they stopped 0.5 m short)
    person = Person(config([[0.0, 0.0], [2.0, 0.0]], speed=0.4, loop=False))
    robot, leaves_s = (2.0, 0.0), 4.0       # they are 0.55 m short of it at 3.6 s
    for i in range(int(30.0 / DT)):
        if i * DT > leaves_s:
            robot = (2.0, min(3.0, robot[1] + 0.3 * DT))      # away, at 0.3 m/s
        person.step(DT, robot, neato.ROBOT_RADIUS_M, round_robot=True)
        if i * DT < leaves_s:
            assert not person.finished
    assert person.finished
    assert (person.x, person.y) == pytest.approx((2.0, 0.0))


def test_a_robot_that_stays_on_a_waypoint_holds_the_person_up_no_longer_than_their_patience():
    # a follower stops when the person stops: with the robot at rest beyond the waypoint, the
    # person waiting for it and it for them stood for ever 0.8 m apart, the rest of the path
    # never walked. After ROBOT_PATIENCE_S the waypoint counts as reached and they walk on
    person = Person(config([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]], speed=0.25, loop=False))
    robot, blocked_s = (2.3, 0.0), 0.0
    for _ in range(int(40.0 / DT)):
        person.step(DT, robot, neato.ROBOT_RADIUS_M, round_robot=True)
        blocked_s += DT * person.blocked
    assert person.finished
    assert (person.x, person.y) == pytest.approx((2.0, 2.0))
    assert blocked_s == pytest.approx(ROBOT_PATIENCE_S, abs=2 * DT)


def test_a_passer_by_on_the_last_waypoint_with_a_follower_close_behind():
    # the one in the way, not the nearest (the robot 0.4 m behind), is the one on the
    # waypoint: it counts as reached (judged by the nearest, the person circled the passer-by)
    person = Person(config([[0.0, 0.0], [4.0, 0.0]], speed=0.25, loop=False))
    passer = (4.0, 0.1)
    for _ in range(int(40.0 / DT)):
        behind = (person.x - 0.4 * math.cos(person.heading_rad),
                  person.y - 0.4 * math.sin(person.heading_rad))
        person.step(DT, behind, neato.ROBOT_RADIUS_M, walkers=[passer], round_robot=True)
    assert person.finished
    assert math.hypot(person.x - passer[0], person.y - passer[1]) >= PASS_M


def test_pass_m_is_kept_from_each_walker_not_only_the_nearest():
    # two passers-by standing, one in the way and one beside the way round them, and the
    # robot 0.4 m behind, the nearest: judged by the nearest alone, a step away from the
    # robot took the person to 0.40 m of a passer-by
    person = Person(config([[0.0, 0.0], [4.0, 0.0]], speed=0.25, loop=False))
    passers, closest = [(2.0, 0.05), (2.2, -0.45)], [math.inf, math.inf]
    for _ in range(int(40.0 / DT)):
        behind = (person.x - 0.4 * math.cos(person.heading_rad),
                  person.y - 0.4 * math.sin(person.heading_rad))
        person.step(DT, behind, neato.ROBOT_RADIUS_M, walkers=passers, round_robot=True)
        closest = [min(c, math.hypot(person.x - px, person.y - py))
                   for c, (px, py) in zip(closest, passers)]
    assert min(closest) >= PASS_M - 1e-6


def test_the_patience_starts_again_at_each_wait():
    # a loop whose turning point the robot stands by: the person waits ROBOT_PATIENCE_S on
    # every lap, not only the first (a patience never reset would be spent after one wait)
    person = Person(config([[0.0, 0.0], [2.0, 0.0]], speed=0.25, loop=True))
    robot, waits, blocked_s, was_blocked = (2.3, 0.0), 0, 0.0, False
    for _ in range(int(50.0 / DT)):
        person.step(DT, robot, neato.ROBOT_RADIUS_M, round_robot=True)
        blocked_s += DT * person.blocked
        waits += person.blocked and not was_blocked
        was_blocked = person.blocked
    assert waits >= 2
    assert blocked_s == pytest.approx(waits * ROBOT_PATIENCE_S, abs=waits * 2 * DT)


def test_a_person_the_world_has_bump_into_the_robot_walks_on_until_a_leg_touches():
    # bumps_into_robot (test/data/worlds/fsm_contact.yaml): the contact the state machine's
    # tests need; by default the person walks round the robot and never touches it
    from warmup_project.sim.core import SimCore
    from warmup_project.world import world_from_dict
    touched, pressed, where = {}, {}, {}
    for bumps in (False, True):
        world = world_from_dict({
            'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
            'person': {'path': [[-0.15, 2.0], [-0.15, -2.0]], 'speed': 0.25, 'loop': False,
                       'bumps_into_robot': bumps}})
        core = SimCore({'noise': False, 'seed': 1}, world)
        touched[bumps], pressed[bumps] = False, False
        while core.now_s < 25.0:        # 4 m at 0.25 m/s, and the way round
            core.step(wanted=())
            touched[bumps] = touched[bumps] or bool(core.robot.contacts)
            pressed[bumps] = pressed[bumps] or core.robot.bump.left_side
        where[bumps] = (core.person.x, core.person.y, core.person.blocked)
    assert touched == {False: False, True: True}
    assert pressed == {False: False, True: True}        # the robot's left switch closed
    assert where[True][2] and where[True][1] > 0.0      # waiting against the robot's side
    assert where[False][:2] == pytest.approx((-0.15, -2.0))     # walked round, on to the end
