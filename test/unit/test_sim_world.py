"""World loading, every refusal, ray casting and distances against analytic answers."""
import math
import os

import numpy as np
import pytest

from warmup_project.geometry import Pose2D
from warmup_project.world import WorldError, available_worlds, load_world, world_from_dict
from warmup_project.world_geometry import World

HERE = os.path.dirname(os.path.abspath(__file__))
BROKEN = os.path.join(HERE, '..', 'data', 'worlds')
SHIPPED = ('empty', 'room', 'corridor', 'person', 'obstacles', 'fsm')
ROOM = [(-2, -2, 2, -2), (2, -2, 2, 2), (2, 2, -2, 2), (-2, 2, -2, -2)]


@pytest.mark.parametrize('name', SHIPPED)
def test_every_shipped_world_loads(name):
    world = load_world(name)
    assert world.name == name
    assert world.segments.shape[1] == 4 and world.obstacles.shape[1] == 3
    assert name in available_worlds()


def test_world_by_path_and_contents():
    world = load_world(os.path.join(HERE, '..', '..', 'worlds', 'room.yaml'))
    assert world.segments.shape == (4, 4)
    assert world.robot_start == Pose2D(0.0, 0.0, 0.0)
    assert world.person is None
    person = load_world('person').person
    assert person.speed_mps <= 0.25 and person.loop
    assert load_world('fsm').person.pauses_s.max() > 0.0


@pytest.mark.parametrize('filename, key', [
    ('unknown_key.yaml', 'wall'),
    ('missing_value.yaml', 'person.speed'),
    ('mistyped_value.yaml', 'robot.yaw'),
    ('robot_in_wall.yaml', 'robot'),
    ('robot_in_obstacle.yaml', 'robot'),
])
def test_broken_worlds_are_refused_naming_file_and_key(filename, key):
    path = os.path.join(BROKEN, filename)
    with pytest.raises(WorldError) as err:
        load_world(path)
    message = str(err.value)
    assert filename in message
    assert '%s:' % key in message


@pytest.mark.parametrize('data, key', [
    ({}, 'robot'),
    ({'robot': {'x': 0, 'y': 0}}, 'robot.yaw'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0, 'z': 1}}, 'robot.z'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': True}}, 'robot.yaw'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': float('nan')}}, 'robot.yaw'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'walls': [[[0, 5]]]}, 'walls[0]'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'walls': [[[0, 5], [1]]]}, 'walls[0][1]'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'walls': 3}, 'walls'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'obstacles': [{'x': 3, 'y': 0}]}, 'obstacles[0].r'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'obstacles': [{'x': 3, 'y': 0, 'r': -1}]},
     'obstacles[0].r'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[2, 0]]}}, 'person.speed'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[2, 0]], 'speed': 9}},
     'person.speed'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [], 'speed': 0.2}}, 'person.path'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[2, 0]], 'speed': 0.2,
                                                      'loop': 'yes'}}, 'person.loop'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[2, 0]], 'speed': 0.2,
                                                      'bumps_into_robot': 1}},
     'person.bumps_into_robot'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[0.1, 0]], 'speed': 0.2}},
     'person.path[0]'),
    ({'robot': {'x': 0, 'y': 0, 'yaw': 0}, 'person': {'path': [[2, 0, -1]], 'speed': 0.2}},
     'person.path[0][2]'),
])
def test_bad_values_are_refused_naming_the_key(data, key):
    with pytest.raises(WorldError) as err:
        world_from_dict(data, source='test.yaml')
    assert str(err.value).startswith('test.yaml: %s:' % key), str(err.value)


def test_a_file_that_is_no_text_or_a_number_too_big_is_refused(tmp_path):
    binary = tmp_path / 'binary.yaml'
    binary.write_bytes(b'robot: {x: 0, y: 0, yaw: 0}\n# \xff\xfe\n')
    with pytest.raises(WorldError) as err:
        load_world(str(binary))
    assert 'UTF-8' in str(err.value)
    with pytest.raises(WorldError) as err:
        world_from_dict({'robot': {'x': 10 ** 400, 'y': 0, 'yaw': 0}}, source='test.yaml')
    assert str(err.value).startswith('test.yaml: robot.x:'), str(err.value)


def test_missing_file_is_refused():
    with pytest.raises(WorldError) as err:
        load_world('no_such_world')
    assert 'no_such_world.yaml' in str(err.value)


def test_rays_against_walls_match_analytic_distances():
    world = World(ROOM)
    angles = np.linspace(-math.pi, math.pi, 721)[:-1]
    ranges, cos_inc = world.cast_rays(0.5, -0.3, angles)
    # analytic: distance to each wall along the ray, the smallest positive one
    c, s = np.cos(angles), np.sin(angles)
    with np.errstate(divide='ignore'):
        tx = np.where(c > 0, (2 - 0.5) / c, np.where(c < 0, (-2 - 0.5) / c, np.inf))
        ty = np.where(s > 0, (2 + 0.3) / s, np.where(s < 0, (-2 + 0.3) / s, np.inf))
    np.testing.assert_allclose(ranges, np.minimum(tx, ty), rtol=1e-9)
    np.testing.assert_allclose(cos_inc[0], 1.0)       # angle -pi: head on into x = -2
    assert np.all((cos_inc > 0) & (cos_inc <= 1.0 + 1e-12))


def test_rays_against_circles_and_misses():
    world = World([], [(3.0, 0.0, 0.5)])
    ranges, cos_inc = world.cast_rays(0.0, 0.0, np.array([0.0, math.pi, math.pi / 2]))
    assert ranges[0] == pytest.approx(2.5)
    assert cos_inc[0] == pytest.approx(1.0)
    assert math.isinf(ranges[1]) and math.isinf(ranges[2])
    # a ray tangent-ish: offset 0.4 from the centre -> range 3 - sqrt(0.25 - 0.16)
    ranges, cos_inc = world.cast_rays(0.0, 0.4, np.array([0.0]))
    assert ranges[0] == pytest.approx(3.0 - math.sqrt(0.25 - 0.16))
    assert cos_inc[0] == pytest.approx(math.sqrt(0.25 - 0.16) / 0.5)


def test_extra_circles_block_walls():
    world = World(ROOM)
    ranges, _ = world.cast_rays(0.0, 0.0, np.array([0.0]), extra_circles=[(1.0, 0.0, 0.1)])
    assert ranges[0] == pytest.approx(0.9)


def test_distance_to_nearest():
    world = World(ROOM, [(1.0, 1.0, 0.2)])
    assert world.distance_to_nearest(0.0, 0.0) == pytest.approx(math.sqrt(2) - 0.2)
    assert world.distance_to_nearest(-1.5, 0.0) == pytest.approx(0.5)
    assert world.distance_to_nearest(1.0, 1.1) == pytest.approx(-0.1)   # inside the obstacle
    assert math.isinf(World().distance_to_nearest(0.0, 0.0))
    # beyond a segment's end: distance to the end point
    assert World([(0, 0, 1, 0)]).distance_to_nearest(2.0, 1.0) == pytest.approx(math.sqrt(2))


# --- furniture -----------------------------------------------------------------------------------

START = {'x': 0, 'y': 0, 'yaw': 0}


def test_furniture_is_groups_of_round_legs_the_laser_and_the_body_meet():
    from warmup_project import neato
    from warmup_project.sim.laser import Laser
    from warmup_project.sim.robot import Robot
    world = world_from_dict({'robot': START, 'walls': [[[-3, -3], [3, -3], [3, 3], [-3, 3],
                                                        [-3, -3]]],
                             'obstacles': [{'x': -2, 'y': -2, 'r': 0.1}],
                             'furniture': [{'type': 'table', 'x': 1.5, 'y': 0.0},
                                           {'type': 'chair', 'x': -1.5, 'y': 1.0,
                                            'yaw': math.pi / 2}]})
    assert len(world.furniture) == 2
    assert world.obstacles.shape == (1 + 4 + 4, 3)
    table = world.furniture[0]
    # legs leg_radius inside the corners of 1.2 x 0.8 m about (1.5, 0)
    np.testing.assert_allclose(sorted(map(tuple, table.legs[:, :2].round(6))),
                               sorted([(2.07, 0.37), (0.93, 0.37), (0.93, -0.37), (2.07, -0.37)]))
    assert np.all(world.furniture[1].legs[:, 2] == pytest.approx(0.015))
    # the laser sees the table's near legs and between them the far ones and the wall
    ranges = Laser(noise=False).scan(world, Pose2D(0.0, 0.0, 0.0))
    assert ranges[0] > 2.0                     # straight ahead between the legs: the far wall
    near_leg = math.degrees(math.atan2(0.37, 0.93 - neato.LASER_X_M))
    index = int(round(near_leg))
    assert ranges[index] == pytest.approx(math.hypot(0.93 - neato.LASER_X_M, 0.37) - 0.03,
                                          abs=0.02)
    # driving at a leg: the body stops against it
    robot = Robot(world, noise=False, wheel_accel_mps2=math.inf)
    robot.reset(Pose2D(0.0, 0.37, 0.0))
    robot.command_wheels(*neato.wheel_speeds(0.2, 0.0))
    for _ in range(500):
        robot.step(0.01)
    assert robot.pose.x == pytest.approx(0.93 - 0.03 - robot.radius_m, abs=1e-3)
    assert neato.front_pressed(robot.bump)


def test_worlds_without_furniture_are_unchanged():
    world = load_world('room')
    assert world.furniture == []
    assert world_from_dict({'robot': START, 'furniture': []}).obstacles.shape == (0, 3)


@pytest.mark.parametrize('furniture, key', [
    ([{'type': 'sofa', 'x': 1, 'y': 1}], 'furniture[0].type'),
    ([{'type': ['table'], 'x': 1, 'y': 1}], 'furniture[0].type'),
    ([{'x': 1, 'y': 1}], 'furniture[0].type'),
    ([{'type': 'table', 'x': 1}], 'furniture[0].y'),
    ([{'type': 'table', 'x': 2, 'y': 2, 'colour': 'red'}], 'furniture[0].colour'),
    ([{'type': 'table', 'x': 2, 'y': 2, 'width': -1}], 'furniture[0].width'),
    ([{'type': 'chair', 'x': 2, 'y': 2, 'leg_radius': 0.3}], 'furniture[0].leg_radius'),
    ([{'type': 'chair', 'x': 2, 'y': 2, 'yaw': 'north'}], 'furniture[0].yaw'),
    ({'type': 'chair', 'x': 2, 'y': 2}, 'furniture'),
    ([{'type': 'chair', 'x': 0.1, 'y': 0.1}], 'robot'),       # the robot starts on a chair leg
])
def test_bad_furniture_is_refused_naming_the_key(furniture, key):
    with pytest.raises(WorldError) as err:
        world_from_dict({'robot': START, 'furniture': furniture}, source='test.yaml')
    assert str(err.value).startswith('test.yaml: %s:' % key), str(err.value)


def test_other_walkers_are_read_like_the_person_and_refused_with_their_key():
    from warmup_project.world import WorldError, world_from_dict
    start = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0}}
    world = world_from_dict(dict(start, others=[{'path': [[1.0, 1.0], [2.0, 1.0, 3.0]],
                                                 'speed': 0.3}]))
    assert world.person is None and len(world.others) == 1
    assert world.others[0].pauses_s.tolist() == [0.0, 3.0]
    for others, key in (([{'path': [[1.0, 1.0]], 'speed': 0.3, 'taps': [0]}], 'others[0].taps'),
                        ([{'path': [[1.0, 1.0]], 'speed': 0.3, 'bumps_into_robot': True}],
                         'others[0].bumps_into_robot'),
                        ([{'path': [[0.0, 0.1]], 'speed': 0.3}], 'others[0].path[0]'),
                        ([{'path': [[1.0, 1.0]], 'speed': -1.0}], 'others[0].speed'),
                        ({'path': [[1.0, 1.0]]}, 'others')):
        with pytest.raises(WorldError, match=key.replace('[', r'\[').replace(']', r'\]')):
            world_from_dict(dict(start, others=others))
