"""Kinematics against the driver's arithmetic, contact, and which bump switch closes."""
import math

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.geometry import Pose2D
from warmup_project.neato import Bump
from warmup_project.sim.robot import Robot, switches_for_bearing
from warmup_project.sim.world import World

DT = 0.01
ROOM = [(-2, -2, 2, -2), (2, -2, 2, 2), (2, 2, -2, 2), (-2, 2, -2, -2)]


def drive(robot, linear, angular, seconds, legs=None):
    robot.command_wheels(*neato.wheel_speeds(linear, angular))
    for _ in range(int(round(seconds / DT))):
        robot.step(DT, legs)


def exact_robot(world=None, pose=None):
    robot = Robot(world or World(), noise=False, wheel_accel_mps2=math.inf)
    if pose is not None:
        robot.reset(pose)
    return robot


def test_straight_line_at_commanded_speed():
    robot = exact_robot()
    drive(robot, 0.2, 0.0, 2.0)
    assert robot.pose.x == pytest.approx(0.4, abs=1e-9)
    assert robot.pose.y == pytest.approx(0.0, abs=1e-12)
    assert robot.twist_mps_radps == pytest.approx((0.2, 0.0))
    assert robot.odom_pose.x == pytest.approx(0.4, abs=1e-9)
    assert robot.encoders_m == pytest.approx((0.4, 0.4))


def test_speed_is_capped_like_the_driver():
    robot = exact_robot()
    drive(robot, 1.0, 0.0, 1.0)
    assert robot.pose.x == pytest.approx(neato.MAX_WHEEL_MPS, abs=1e-9)
    # on the spot: 300 mm/s per wheel -> 0.3 / 0.124 rad/s
    robot = exact_robot()
    drive(robot, 0.0, 10.0, 0.5)
    assert robot.twist_mps_radps[1] == pytest.approx(neato.MAX_WHEEL_MPS / neato.HALF_WHEEL_BASE_M)
    assert math.hypot(robot.pose.x, robot.pose.y) < 1e-12


@pytest.mark.parametrize('linear, angular', [(0.1, 0.5), (0.2, -1.0), (0.3, 1.0), (-0.1, 0.3)])
def test_arcs_follow_the_driver_arithmetic(linear, angular):
    robot = exact_robot()
    seconds = 1.5
    drive(robot, linear, angular, seconds)
    v, w = neato.body_twist(*neato.wheel_speeds(linear, angular))
    yaw = w * seconds
    assert robot.pose.yaw == pytest.approx(math.atan2(math.sin(yaw), math.cos(yaw)), abs=1e-9)
    assert robot.pose.x == pytest.approx(v / w * math.sin(yaw), abs=1e-9)
    assert robot.pose.y == pytest.approx(v / w * (1 - math.cos(yaw)), abs=1e-9)
    # exact odometry equals the truth from the start
    assert robot.odom_pose.x == pytest.approx(robot.pose.x, abs=1e-6)
    assert robot.odom_pose.y == pytest.approx(robot.pose.y, abs=1e-6)


def test_acceleration_is_limited_and_accel_reads_it():
    robot = Robot(World(), noise=False)
    robot.command_wheels(0.3, 0.3)
    robot.step(DT)
    assert robot.twist_mps_radps[0] == pytest.approx(robot.wheel_accel_mps2 * DT)
    assert robot.accel_g[0] == pytest.approx(robot.wheel_accel_mps2 / 9.80665)
    assert robot.accel_g[2] == 1.0


def test_stops_against_a_wall_front_switches_close():
    robot = exact_robot(World(ROOM))
    drive(robot, 0.3, 0.0, 10.0)
    assert robot.pose.x == pytest.approx(2.0 - neato.ROBOT_RADIUS_M, abs=1e-3)
    assert robot.pose.x <= 2.0 - neato.ROBOT_RADIUS_M + 1e-9
    assert robot.bump == Bump(True, False, True, False)
    assert robot.blocked and robot.twist_mps_radps[0] == pytest.approx(0.0, abs=1e-3)
    # the stalled wheels do not run odometry away
    assert robot.odom_pose.x == pytest.approx(robot.pose.x, abs=1e-3)
    # backing off opens the switches
    drive(robot, -0.1, 0.0, 0.5)
    assert robot.bump == neato.NO_BUMP
    # turning on the spot against a wall is allowed
    drive(robot, 0.3, 0.0, 2.0)
    drive(robot, 0.0, 1.0, 1.0)
    assert robot.pose.yaw == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize('yaw_deg, expected', [
    (0.0, Bump(True, False, True, False)),       # head on: both front switches
    (30.0, Bump(False, False, True, False)),     # wall ahead-right of the heading
    (-30.0, Bump(True, False, False, False)),    # wall ahead-left
    (90.0, Bump(False, False, False, True)),     # wall on the right side
    (-90.0, Bump(False, True, False, False)),    # wall on the left side
    (180.0, neato.NO_BUMP),                      # wall behind: no switch there
])
def test_which_switch_closes(yaw_deg, expected):
    """The robot sits touching the wall x = 2, turned so the wall is at -yaw from its heading."""
    start = Pose2D(2.0 - neato.ROBOT_RADIUS_M - 0.001, 0.0, math.radians(yaw_deg))
    robot = exact_robot(World(ROOM), start)
    robot.step(DT)
    assert robot.bump == expected


def test_switch_bearings():
    assert switches_for_bearing(math.radians(20)) == Bump(True, False, False, False)
    assert switches_for_bearing(math.radians(-20)) == Bump(False, False, True, False)
    assert switches_for_bearing(math.radians(100)) == Bump(False, True, False, False)
    assert switches_for_bearing(math.radians(-100)) == Bump(False, False, False, True)


def test_corner_closes_front_and_side():
    start = Pose2D(2.0 - neato.ROBOT_RADIUS_M - 0.001, 2.0 - neato.ROBOT_RADIUS_M - 0.001, 0.0)
    robot = exact_robot(World(ROOM), start)
    robot.step(DT)
    assert robot.bump == Bump(True, True, True, False)


def test_stops_against_an_obstacle_and_a_leg():
    robot = exact_robot(World([], [(1.0, 0.0, 0.2)]))
    drive(robot, 0.3, 0.0, 5.0)
    assert robot.pose.x == pytest.approx(1.0 - 0.2 - neato.ROBOT_RADIUS_M, abs=1e-3)
    assert neato.front_pressed(robot.bump)
    robot = exact_robot()
    legs = np.array([[1.0, 0.1, 0.06], [1.0, -0.15, 0.06]])
    drive(robot, 0.3, 0.0, 5.0, legs)
    assert math.hypot(1.0 - robot.pose.x, 0.1 - robot.pose.y) >= 0.06 + neato.ROBOT_RADIUS_M
    assert robot.bump.left_front and not robot.bump.left_side


def test_press_front_lasts_its_time():
    robot = exact_robot()
    robot.press_front(0.2)
    robot.step(DT)
    assert robot.bump == Bump(True, False, True, False)
    for _ in range(25):
        robot.step(DT)
    assert robot.bump == neato.NO_BUMP


def test_noisy_odometry_drifts_a_little_and_is_seeded():
    def run(seed):
        robot = Robot(World(), np.random.default_rng(seed), noise=True)
        drive(robot, 0.2, 0.3, 10.0)
        return robot
    a, b, c = run(1), run(1), run(2)
    assert a.odom_pose == b.odom_pose
    assert a.odom_pose != c.odom_pose
    error = math.hypot(a.odom_pose.x - a.pose.x, a.odom_pose.y - a.pose.y)
    assert 0.0 < error < 0.1       # ~2 m driven: centimetres, not decimetres


def test_non_finite_command_stops():
    robot = exact_robot()
    robot.command_wheels(float('nan'), 0.1)
    robot.step(DT)
    assert robot.pose == Pose2D(0.0, 0.0, 0.0)
