"""Kinematics against the driver's arithmetic, contact (pivot, slide, stall: judged by the true
pose), which bump switch closes, and the ground truth of contact."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from warmup_project import neato
from warmup_project.geometry import Pose2D
from warmup_project.neato import Bump
from warmup_project.sim.robot import WHEEL_ACCEL_MPS2 as WHEEL_ACCEL, Robot, contact_sectors, switches_for_bearing
from warmup_project.world_geometry import World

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


# --- contact: pivot, slide or stall, judged by the true pose ---------------------------------

WALL_X = 2.0                                  # the room's wall in front of a robot facing +x
TOUCHING_X = WALL_X - neato.ROBOT_RADIUS_M    # the centre of a body touching it
PENETRATION_TOLERANCE_M = 1e-6


def gap_to_everything(robot, legs=None):
    """The true gap (m) between the robot's body and the nearest wall, obstacle or leg."""
    x, y = robot.pose.x, robot.pose.y
    gap = robot.world.distance_to_nearest(x, y) - robot.radius_m
    if legs is not None:
        gap = min([gap] + [math.hypot(lx - x, ly - y) - lr - robot.radius_m for lx, ly, lr in legs])
    return gap


def pinned_head_on():
    robot = exact_robot(World(ROOM))
    drive(robot, 0.3, 0.0, 8.0)
    return robot


def test_head_on_stays_pinned():
    robot = pinned_head_on()
    before = robot.pose
    drive(robot, 0.3, 0.0, 5.0)
    assert robot.pose.x == pytest.approx(TOUCHING_X, abs=1e-3)
    assert robot.pose.x <= TOUCHING_X + PENETRATION_TOLERANCE_M
    assert robot.pose.y == pytest.approx(before.y, abs=1e-9)
    assert robot.pose.yaw == pytest.approx(before.yaw, abs=1e-9)
    assert robot.blocked and robot.bump == Bump(True, False, True, False)
    assert robot.odom_pose.x == pytest.approx(robot.pose.x, abs=1e-3)   # no runaway odometry


@pytest.mark.parametrize('angular', [1.0, -1.0])
def test_pinned_robot_turns_in_place(angular):
    robot = pinned_head_on()
    x, y = robot.pose.x, robot.pose.y
    drive(robot, 0.0, angular, 1.0)
    assert robot.pose.yaw == pytest.approx(angular, abs=1e-6)
    assert (robot.pose.x, robot.pose.y) == pytest.approx((x, y), abs=1e-9)
    assert robot.odom_pose.yaw == pytest.approx(angular, abs=1e-6)


def test_wall_on_the_left_turning_away_it_leaves():
    """A robot that hit a wall on its left while driving straight turns away and drives off."""
    wall_y = 2.0
    robot = exact_robot(World(ROOM), Pose2D(0.0, 1.5, math.radians(60.0)))
    drive(robot, 0.2, 0.0, 5.0)
    assert gap_to_everything(robot) < 1e-3           # touching the wall y = 2, ahead-left
    yaw_at_contact = robot.pose.yaw
    drive(robot, 0.2, -0.5, 4.0)
    assert robot.pose.yaw == pytest.approx(yaw_at_contact - 2.0, abs=1e-3)   # turned right
    assert wall_y - robot.pose.y - robot.radius_m > 0.1                     # and left the wall
    assert robot.bump == neato.NO_BUMP


def test_at_30_degrees_to_a_wall_it_slides_along():
    heading = math.radians(60.0)                # 30 degrees from the wall x = 2, which runs along y
    robot = exact_robot(World(ROOM), Pose2D(TOUCHING_X - 1e-4, 0.0, heading))
    seconds = 2.0
    drive(robot, 0.2, 0.0, seconds)
    free_run = 0.2 * seconds
    along = robot.pose.y
    assert 0.5 * free_run * math.cos(math.radians(30.0)) < along < free_run   # slides, slowed
    assert robot.pose.x == pytest.approx(TOUCHING_X, abs=1e-3)                # along the wall
    assert robot.pose.x <= TOUCHING_X + PENETRATION_TOLERANCE_M
    assert robot.pose.yaw == pytest.approx(heading, abs=1e-9)
    assert robot.bump.right_side                                              # wall at -60 deg


def test_head_on_with_little_angle_stalls():
    """Friction: a push within atan(1 / friction) of head on does not scrape along."""
    heading = math.radians(5.0)
    robot = exact_robot(World(ROOM), Pose2D(TOUCHING_X - 1e-4, 0.0, heading))
    drive(robot, 0.3, 0.0, 2.0)
    assert abs(robot.pose.y) < 1e-3


def test_a_robot_that_hit_while_turning_obeys_the_next_command():
    robot = exact_robot(World(ROOM), Pose2D(TOUCHING_X - 0.05, 0.0, 0.0))
    drive(robot, 0.25, 0.8, 0.6)
    assert robot.blocked
    for angular in (-1.5, 0.0, 0.5):
        yaw = robot.pose.yaw
        drive(robot, 0.0, angular, 1.0)
        turned = math.atan2(math.sin(robot.pose.yaw - yaw), math.cos(robot.pose.yaw - yaw))
        assert turned == pytest.approx(angular, abs=1e-3)
    drive(robot, 0.0, 0.0, 0.1)
    x = robot.pose.x
    drive(robot, -0.2, 0.0, 1.0)           # and backs off when told to
    assert robot.pose.x < x - 0.15


def test_the_motors_ramp_while_the_body_is_pinned():
    """With finite acceleration, the turn rate builds up against a wall as in free space."""
    robot = Robot(World(ROOM), noise=False)
    drive(robot, 0.3, 0.0, 10.0)
    assert robot.blocked
    yaw = robot.pose.yaw
    drive(robot, 0.3, -0.54, 3.0)
    assert robot.pose.yaw < yaw - 0.5


def test_a_corner_stops_the_body_on_both_walls():
    robot = exact_robot(World(ROOM), Pose2D(1.0, 1.0, math.radians(45.0)))
    drive(robot, 0.3, 0.0, 10.0)
    assert robot.pose.x == pytest.approx(TOUCHING_X, abs=1e-3)
    assert robot.pose.y == pytest.approx(TOUCHING_X, abs=1e-3)
    assert gap_to_everything(robot) >= -PENETRATION_TOLERANCE_M


def test_slides_round_an_obstacle_and_a_leg():
    # met 24 degrees off its centre line: more than atan(friction), so it scrapes round
    robot = exact_robot(World([], [(1.0, 0.15, 0.2)]))
    drive(robot, 0.2, 0.0, 12.0)
    assert robot.pose.x > 1.0
    assert gap_to_everything(robot) >= -PENETRATION_TOLERANCE_M
    robot = exact_robot()
    legs = np.array([[1.0, 0.1, 0.06]])
    drive(robot, 0.2, 0.0, 12.0, legs)
    assert robot.pose.x > 1.0
    assert gap_to_everything(robot, legs) >= -PENETRATION_TOLERANCE_M


def test_rear_contact_is_in_the_ground_truth_but_closes_no_switch():
    robot = exact_robot(World(ROOM), Pose2D(-1.0, 0.0, 0.0))
    drive(robot, -0.3, 0.0, 6.0)
    assert robot.pose.x == pytest.approx(-WALL_X + neato.ROBOT_RADIUS_M, abs=1e-3)
    assert robot.bump == neato.NO_BUMP                   # the Neato has no rear switch
    assert len(robot.contacts) == 1
    assert abs(robot.contacts[0]) == pytest.approx(math.pi, abs=1e-6)
    point = robot.contact_points[0]
    assert (point.x, point.y) == pytest.approx((-WALL_X, 0.0), abs=1e-3)
    assert contact_sectors(robot.contacts) == (False, False, False, False, True)
    assert robot.encoders_m[0] == pytest.approx(robot.pose.x + 1.0, abs=1e-3)  # no runaway


def test_gazebo_bump_model_any_contact_closes_all_four():
    robot = Robot(World(ROOM), noise=False, wheel_accel_mps2=math.inf, bump_model='gazebo')
    robot.reset(Pose2D(-1.0, 0.0, 0.0))
    drive(robot, -0.3, 0.0, 6.0)
    assert robot.bump == Bump(True, True, True, True)
    drive(robot, 0.2, 0.0, 1.0)
    assert robot.bump == neato.NO_BUMP
    with pytest.raises(ValueError):
        Robot(World(), bump_model='stage')


def test_odometry_can_start_away_from_zero():
    robot = exact_robot()
    robot.reset_odom((1.0, -2.0, 0.5))
    drive(robot, 0.2, 0.0, 1.0)
    assert robot.odom_pose.x == pytest.approx(1.0 + 0.2 * math.cos(0.5), abs=1e-9)
    assert robot.odom_pose.y == pytest.approx(-2.0 + 0.2 * math.sin(0.5), abs=1e-9)


CLUTTER = World(ROOM + [(-0.5, -1.0, 0.5, -0.6)], [(1.0, 0.8, 0.25), (-1.0, 1.0, 0.15)])
COMMAND = st.tuples(st.floats(-0.4, 0.4), st.floats(-3.0, 3.0), st.floats(0.05, 1.5))


@settings(max_examples=60, deadline=None)
@given(st.lists(COMMAND, min_size=1, max_size=12), st.booleans())
def test_the_body_never_penetrates_anything(commands, ramped):
    """Property: whatever it is told, the body stays out of walls, obstacles and legs."""
    robot = Robot(CLUTTER, noise=False, wheel_accel_mps2=WHEEL_ACCEL if ramped else math.inf)
    legs = np.array([[0.6, 0.0, 0.06], [0.6, 0.25, 0.06]])
    for linear, angular, seconds in commands:
        robot.command_wheels(*neato.wheel_speeds(linear, angular))
        for _ in range(int(round(seconds / DT))):
            robot.step(DT, legs)
            assert gap_to_everything(robot, legs) >= -PENETRATION_TOLERANCE_M


def test_profiles_scale_commands_as_their_driver_does():
    from warmup_project.sim import profiles
    robot_profile, gazebo = profiles.profile('neato'), profiles.profile('gazebo')
    # a missing beam read as 1000 m gave w = -1998 rad/s: the robot spins at -2.4 rad/s
    left, right = profiles.wheel_speeds(robot_profile, 0.1, -1998.0)
    assert neato.body_twist(left, right)[1] == pytest.approx(-neato.MAX_ANGULAR_RADPS, rel=1e-3)
    assert (left, right) == neato.wheel_speeds(0.1, -1998.0)
    assert profiles.wheel_speeds(gazebo, 1.0, 0.0) == (1.0, 1.0)          # Gazebo: no cap
    assert profiles.wheel_speeds(gazebo, float('inf'), 0.0) == (0.0, 0.0)
    robot = profiles.make_robot(gazebo, World(ROOM), noise=False, wheel_accel_mps2=math.inf)
    robot.command_wheels(*profiles.wheel_speeds(gazebo, 0.6, 0.0))
    for _ in range(100):
        robot.step(DT)
    assert robot.pose.x == pytest.approx(0.6, abs=1e-9)
    robot.reset(Pose2D(TOUCHING_X - 1e-4, 0.0, 0.0))
    robot.step(DT)
    assert robot.bump == Bump(True, True, True, True)      # any contact presses all four
    assert gazebo.laser_frame == 'laser_link' and gazebo.odom_child_frame == 'base_footprint'
