"""ObstacleAvoid with method 'planner', in lockstep (no master): it arrives where the field
alone gets stuck, it stops with UNREACHABLE at an enclosed goal, and it shows its grid and path."""
import numpy as np
import pytest
import rospy
from nav_msgs.msg import OccupancyGrid, Path

from warmup_project import neato, score
from warmup_project.controllers import obstacle_avoid
from warmup_project.controllers.base import DONE, UNREACHABLE
from warmup_project.controllers.obstacle_avoid import ObstacleAvoid, grid_message, path_message
from warmup_project.evaluate.lockstep import Lockstep, LockstepIO, quiet_ros_logging
from warmup_project.geometry import Pose2D
from warmup_project.perception.occupancy import LocalGrid
from warmup_project.world import load_world, world_from_dict

quiet_ros_logging()

GOAL_M = 0.2                # the evaluator's success: this near the goal by ground truth
ROOM = [[-1.0, -2.0], [5.0, -2.0], [5.0, 2.0], [-1.0, 2.0], [-1.0, -2.0]]
# a wall across the straight line to the goal (4, 0), the way round it a 0.8 m gap at its end
WALL_WITH_A_GAP = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
                   'walls': [ROOM, [[2.0, -2.0], [2.0, 1.2]]]}
# the goal (3, 0) in a closed 1 m box
ENCLOSED_GOAL = {'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0},
                 'walls': [[[-1.0, -2.5], [6.0, -2.5], [6.0, 2.5], [-1.0, 2.5], [-1.0, -2.5]],
                           [[2.5, -0.5], [3.5, -0.5], [3.5, 0.5], [2.5, 0.5], [2.5, -0.5]]]}
UNREACHABLE_BY_S = 60.0     # the box is seen all round, and given up on, well before this


def run(world, goal, duration_s=90.0, io_class=None, seed=1, **params):
    overrides = dict({'method': 'planner', 'goal_x': goal[0], 'goal_y': goal[1]}, **params)
    runner = Lockstep(world, {'seed': seed}, duration_s=duration_s,
                      score_config=score.ScoreConfig(
                          task='goal', goal_x=goal[0], goal_y=goal[1], segments=world.segments,
                          obstacles=world.obstacles, start_pose=tuple(world.robot_start)),
                      params={'~' + k: v for k, v in overrides.items()})
    if io_class is not None:
        runner.io = io_class(runner, runner.io.params)
    controller = ObstacleAvoid(io=runner.io)
    outcome = runner.run(controller.run)
    ended_s = runner.now_s()
    return outcome, ended_s, runner, controller


def assert_arrived(outcome, runner):
    runner.advance_to(runner.now_s() + 1.0)
    f = runner.scorer.figures()
    assert outcome == DONE
    assert f['final_goal_distance_m'] <= GOAL_M
    assert f['touches'] == 0


def test_the_planner_reaches_the_goal_of_the_obstacles_world():
    outcome, _, runner, controller = run(load_world('obstacles'), (3.5, 0.0))
    assert_arrived(outcome, runner)
    assert controller.local.plans > 0 and controller.local.failures == 0


def test_the_planner_finds_the_gap_at_the_end_of_a_wall_across_the_way():
    outcome, ended_s, runner, _ = run(world_from_dict(WALL_WITH_A_GAP), (4.0, 0.0))
    assert_arrived(outcome, runner)
    assert ended_s < 60.0


def test_an_enclosed_goal_ends_unreachable_with_the_robot_stopped(monkeypatch):
    warnings = []
    monkeypatch.setattr(rospy, 'logwarn', lambda text, *args: warnings.append(text))
    speeds = []
    outcome, ended_s, runner, controller = run(world_from_dict(ENCLOSED_GOAL), (3.0, 0.0))
    assert outcome == UNREACHABLE
    assert ended_s < UNREACHABLE_BY_S
    assert controller.local.no_path_s(ended_s) >= obstacle_avoid.UNREACHABLE_S
    runner.probes.append(lambda r: speeds.append(r.core.robot.twist_mps_radps))
    runner.advance_to(ended_s + 3.0)            # the wheels' ramp down, then at rest
    assert all(abs(v) < 1e-3 and abs(w) < 1e-3 for v, w in speeds[-100:])
    assert runner.scorer.figures()['touches'] == 0
    assert len([w for w in warnings if 'no way to the goal' in w]) == 1


class RecordingIO(LockstepIO):
    """LockstepIO that also keeps what is published for rviz (the real one drops it)."""

    def publisher(self, topic, msg_type, latch=False):
        if msg_type in (OccupancyGrid, Path):
            return _Recorder(self, topic)
        return super(RecordingIO, self).publisher(topic, msg_type, latch)


class _Recorder(object):
    def __init__(self, io, topic):
        self.io, self.topic = io, topic

    def publish(self, msg):
        self.io.published.setdefault(self.topic, []).append((self.io.now_s(), msg))


def test_the_grid_and_the_path_go_out_through_the_io_for_rviz():
    _, _, runner, _ = run(load_world('obstacles'), (3.5, 0.0), duration_s=5.0,
                          io_class=RecordingIO)
    grids = runner.io.published['obstacle_avoid/grid']
    paths = runner.io.published['obstacle_avoid/path']
    assert 4 <= len(grids) <= 6                 # about 1 Hz over 5 s
    # a plan at every scan read, 5 Hz; the sim's blind scans (no return at all) stop the loop
    assert 15 <= len(paths) <= 25
    t, msg = grids[-1]
    assert msg.header.frame_id == 'odom' and msg.header.stamp.to_sec() == pytest.approx(t)
    assert max(msg.data) == 100 and min(msg.data) == -1 and 0 in msg.data
    t, msg = paths[-1]
    assert msg.header.frame_id == 'odom' and len(msg.poses) > 1


def test_only_the_planner_publishes_a_grid_and_a_path():
    _, _, runner, controller = run(load_world('obstacles'), (3.5, 0.0), duration_s=1.0,
                                   io_class=RecordingIO, method='field')
    assert controller.local is None and not runner.io.published


def test_the_grid_message_is_row_major_in_x_from_the_windows_corner():
    grid = LocalGrid(size_m=1.0, resolution_m=0.1, centre_xy=(2.0, 3.0))
    ix, iy = grid.world_to_cell((2.33, 2.81))
    grid.logodds[ix, iy] = grid.max_logodds         # occupied
    grid.logodds[0, 1] = grid.min_logodds           # free
    msg = grid_message(grid)
    assert msg.info.width == msg.info.height == 10 and msg.info.resolution == pytest.approx(0.1)
    corner = (msg.info.origin.position.x, msg.info.origin.position.y)
    assert corner == pytest.approx(tuple(grid.cell_to_world((0, 0)) - 0.05))
    assert msg.data[iy * msg.info.width + ix] == 100
    assert msg.data[1 * msg.info.width + 0] == 0
    assert sorted(msg.data).count(-1) == 98
    # the cell the message puts at (ix, iy) covers the point in odom
    x = corner[0] + (ix + 0.5) * msg.info.resolution
    y = corner[1] + (iy + 0.5) * msg.info.resolution
    assert abs(x - 2.33) <= 0.05 and abs(y - 2.81) <= 0.05


def test_the_grid_message_carries_the_scan_match_correction_in_its_origin():
    from warmup_project.geometry import compose, yaw_from_quaternion
    grid = LocalGrid(size_m=1.0, resolution_m=0.1, centre_xy=(2.0, 3.0))
    odom_of = (0.05, -0.03, 0.02)        # the grid's frame seen in odom
    msg = grid_message(grid, None, odom_of)
    o = msg.info.origin
    corner = tuple(grid.cell_to_world((0, 0)) - 0.05)
    assert (o.position.x, o.position.y) == pytest.approx(compose(odom_of, corner + (0.0,))[:2])
    q = o.orientation
    assert yaw_from_quaternion(q.x, q.y, q.z, q.w) == pytest.approx(0.02)


def test_the_path_message_holds_the_points_in_odom():
    msg = path_message(np.array([[0.0, 0.0], [0.5, 0.1], [1.0, 0.3]]))
    assert msg.header.frame_id == 'odom'
    assert [(p.pose.position.x, p.pose.position.y) for p in msg.poses] == \
        [(0.0, 0.0), (0.5, 0.1), (1.0, 0.3)]
    assert path_message(None).poses == []


def test_a_scan_that_comes_before_the_first_odometry_goes_into_the_grid_from_the_first_pose():
    import math
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan
    runner = Lockstep(load_world('obstacles'), {'seed': 1}, duration_s=1.0,
                      params={'~method': 'planner'})
    controller = ObstacleAvoid(io=runner.io)
    scan = LaserScan(angle_min=0.0, angle_max=2.0 * math.pi, angle_increment=math.pi / 180.0,
                     range_min=0.02, range_max=5.0, ranges=[2.0] * 361)
    scan.header.frame_id = 'base_laser_link'
    controller.on_scan(scan)                # on a real robot the laser may speak first
    odom = Odometry()
    odom.pose.pose.orientation.w = 1.0
    controller.on_odom(odom)
    controller.plan_on_scan(0.1)            # was a TypeError (no pose for the scan): exit 1
    assert controller.local.grid.occupied().sum() > 100


def test_the_plans_are_made_in_the_scan_callback_and_never_hold_back_a_control_step(
        monkeypatch):
    # under ROS on_scan runs on rospy's subscriber thread and step() on the control loop: a
    # plan (tens of ms) made in step() would delay every command behind it
    where = []
    inside = {'step': False}
    replan, step = obstacle_avoid.LocalPlanner.replan, ObstacleAvoid.step

    def recorded_replan(self, *args):
        where.append('step' if inside['step'] else 'on_scan')
        return replan(self, *args)

    def recorded_step(self, now_s):
        inside['step'] = True
        try:
            return step(self, now_s)
        finally:
            inside['step'] = False
    monkeypatch.setattr(obstacle_avoid.LocalPlanner, 'replan', recorded_replan)
    monkeypatch.setattr(ObstacleAvoid, 'step', recorded_step)
    outcome, _, runner, controller = run(load_world('obstacles'), (3.5, 0.0))
    assert_arrived(outcome, runner)
    assert len(where) > 50
    assert where.count('step') <= 1         # at most a scan read before the goal was fixed


def test_the_control_loop_reads_the_clearance_of_the_last_plan_not_a_grid_being_updated():
    import math
    from warmup_project import neato
    from warmup_project.control.local_planner import LocalPlanner
    local = LocalPlanner()
    ranges = [1.0] * neato.SCAN_BEAMS      # a ring of wall 1 m round the robot
    assert local.clearance_m((0.0, 0.0)) == math.inf        # no plan yet
    local.add_scan((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), ranges, 0.0, 2 * math.pi / 360, 5.0)
    local.replan(0.0, (0.0, 0.0, 0.0), (0.3, 0.0))
    seen = local.clearance_m((0.0, 0.0))
    assert seen == pytest.approx(1.0 - neato.ROBOT_RADIUS_M, abs=0.08)
    # the next scans (a wall 0.5 m away) go into the grid: the plan's view is unchanged
    for _ in range(5):
        local.add_scan((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), [0.5] * neato.SCAN_BEAMS, 0.0,
                       2 * math.pi / 360, 5.0)
    assert local.clearance_m((0.0, 0.0)) == seen
    local.replan(0.1, (0.0, 0.0, 0.0), (0.3, 0.0))
    assert local.clearance_m((0.0, 0.0)) < seen


def test_a_planner_that_raises_ends_the_run_stopped_not_driving_on(monkeypatch):
    # on rospy's subscriber thread an exception in the plan would only be logged, and the
    # robot drive on along its last path: the run ends 'aborted' instead, the robot stopped
    from warmup_project.controllers.base import ABORTED
    replan = obstacle_avoid.LocalPlanner.replan
    calls = []

    def failing(self, *args):
        calls.append(1)
        if len(calls) > 10:
            raise RuntimeError('a planner bug')
        return replan(self, *args)
    monkeypatch.setattr(obstacle_avoid.LocalPlanner, 'replan', failing)
    monkeypatch.setattr(rospy, 'logerr', lambda *args: None)
    outcome, ended_s, runner, controller = run(load_world('obstacles'), (3.5, 0.0))
    assert outcome == ABORTED
    assert 'a planner bug' in controller._plan_error
    assert ended_s < 5.0
    assert runner.core.wheels_cmd == (0.0, 0.0)


def test_the_arc_guard_keeps_what_it_saw_near_the_body_after_the_laser_stops_seeing_it():
    # a wall end seen edge on, or in a run of dropped beams: seen in one scan, then not
    runner = Lockstep(load_world('obstacles'), {'seed': 1}, duration_s=10.0)
    controller = ObstacleAvoid(io=runner.io, overrides={'method': 'planner'})
    here = Pose2D(0.0, 0.0, 0.0)
    controller.pose = controller.scan_pose = here

    def scan_at(t_s, *points):
        controller.scan, controller.scan_time_s = neato.Scan(list(points), 361), t_s
        runner.advance_to(t_s)
        return controller.guarded_points(controller.points_now(t_s, controller.memory))

    near, far, wall = (0.35, 0.1), (1.5, 0.0), (0.0, 1.0)
    first = scan_at(0.0, near, far, wall)
    assert len(first) >= 3
    later = scan_at(2.0, wall)          # past ~memory_s: only the near point is still held
    assert any(np.allclose(p, near) for p in later)
    assert not any(np.allclose(p, far) for p in later)
    gone = scan_at(3.5, wall)           # past ~near_memory_s
    assert not any(np.allclose(p, near) for p in gone)


@pytest.mark.parametrize('tolerance_m', [0.02, 0.03])
def test_a_goal_tolerance_tighter_than_the_pursuits_is_still_reached(tolerance_m):
    """The pursuits stopped 5 cm short of the path's end whatever ~goal_tolerance_m said: with
    2 cm the robot stood there until it gave the goal up as unreachable."""
    world = world_from_dict({'robot': {'x': 0.0, 'y': 0.0, 'yaw': 0.0}, 'walls': [ROOM]})
    outcome, ended_s, runner, controller = run(world, (1.0, 0.0), duration_s=40.0,
                                               goal_tolerance_m=tolerance_m)
    assert outcome == DONE and ended_s < 20.0, (outcome, ended_s)
