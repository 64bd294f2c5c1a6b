"""control/stall.py: asked to move and not moving, for timeout_s, is a stall."""
import math

from warmup_project.control.stall import StallWatch

T = 4.0


def run(watch, poses, linear=0.2, angular=0.0, pressed=False, dt=0.1):
    """Feed (t, pose) at dt; the first time update() says stalled, or None."""
    for k, pose in enumerate(poses):
        if watch.update(k * dt, pose, linear, angular, pressed):
            return k * dt
    return None


def test_a_robot_that_does_not_move_for_the_timeout_is_stalled():
    at = run(StallWatch(T), [(1.0, 2.0, 0.3)] * 60)
    assert at is not None and abs(at - T) < 0.11


def test_a_robot_that_drives_or_turns_is_not():
    assert run(StallWatch(T), [(0.02 * k, 0.0, 0.0) for k in range(100)]) is None
    assert run(StallWatch(T), [(0.0, 0.0, 0.06 * k) for k in range(100)], linear=0.0,
               angular=0.6) is None


def test_standing_when_not_asked_to_move_is_no_stall():
    assert run(StallWatch(T), [(0.0, 0.0, 0.0)] * 100, linear=0.0, angular=0.0) is None
    # a pause (zero command) restarts the count
    watch = StallWatch(T)
    assert run(watch, [(0.0, 0.0, 0.0)] * 30) is None
    watch.update(3.05, (0.0, 0.0, 0.0), 0.0, 0.0)
    assert not any(watch.update(3.1 + 0.1 * k, (0.0, 0.0, 0.0), 0.2, 0.0) for k in range(35))


def test_pushing_forward_against_a_closed_front_switch_is_a_stall_though_the_wheels_slip():
    """A real Neato's wheels may slip against a wall: odometry moves, the switch stays closed."""
    at = run(StallWatch(T), [(0.02 * k, 0.0, 0.0) for k in range(100)], pressed=True)
    assert at is not None and abs(at - T) < 0.11
    # backing away with the switch closed is not pushing
    assert run(StallWatch(T), [(-0.02 * k, 0.0, 0.0) for k in range(100)], linear=-0.1,
               pressed=True) is None


def test_a_pose_that_is_no_pose_is_not_judged():
    assert run(StallWatch(T), [(math.nan, 0.0, 0.0)] * 100) is None


def test_a_square_driven_blind_into_a_wall_is_given_up_not_pushed_for_good():
    """The laser blind from the start (a fault), a wall 0.6 m ahead: the square's first side
    runs into it. Only the laser pauses a side, so the robot pushed against the wall for as
    long as it ran; now it gives the square up blocked_timeout_s after it stopped moving."""
    from warmup_project.controllers.base import DONE
    from warmup_project.controllers.drive_square import DriveSquare
    from warmup_project.evaluate.lockstep import Lockstep, quiet_ros_logging
    from warmup_project.sim import faults
    from warmup_project.world import world_from_dict
    quiet_ros_logging()
    world = world_from_dict({'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
                             'walls': [[[0.77, -3.0], [0.77, 3.0]]]})
    runner = Lockstep(world, {'seed': 1, 'faults': [faults.make_fault('laser_blind', 0.0, 120.0)]},
                      duration_s=60.0)
    ctl = DriveSquare(io=runner.io)
    assert runner.run(ctl.run) == DONE
    assert runner.now_s() < 20.0, 'gave up at %.1f s' % runner.now_s()
    runner.advance_to(runner.now_s() + 1.0)
    assert abs(runner.core.robot.twist_mps_radps[0]) < 1e-6      # and stands
