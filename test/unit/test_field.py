"""ObstacleAvoid's pure floors: the potential field, its two fixes, the speed law, the bump reflex.

No ROS master: perception.field and control.field_law are plain numpy. The last tests run the
field on every scan of a real recording (skipped, saying why, when the bags are absent).
"""
import math
import os

import numpy as np
import pytest

from warmup_project import neato
from warmup_project.control.bump_reaction import BumpReaction
from warmup_project.control.field_law import FieldLaw
from warmup_project.geometry import to_local
from warmup_project.control import field_navigator
from warmup_project.perception import field
from warmup_project.perception.field import LEFT, RIGHT

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BAGS = os.environ.get('WARMUP_BAGS', os.path.join(ROOT, '..', 'shared', 'bags'))
OBSTACLE_BAG = os.path.join(BAGS, 'obstacle_avoid_bumps_2018-09-20.bag')
FAR_GOAL = (3.0, 0.0)


def circle(cx, cy, r, n=60):
    a = np.linspace(-math.pi, math.pi, n, endpoint=False)
    return np.column_stack((cx + r * np.cos(a), cy + r * np.sin(a)))


def seg(a, b, step_m=0.02):
    n = int(math.hypot(b[0] - a[0], b[1] - a[1]) / step_m) + 1
    return np.column_stack((np.linspace(a[0], b[0], n), np.linspace(a[1], b[1], n)))


def bearing(v):
    return math.atan2(v[1], v[0])


# --- attraction and repulsion -------------------------------------------------------------

def test_attraction_points_at_the_goal_and_saturates_by_tanh():
    pf = field.PotentialField(attract_gain=2.0, attract_scale_m=0.5)
    far = pf.attractive((0.0, 10.0))
    assert far == pytest.approx([0.0, 2.0], abs=1e-6)
    near = pf.attractive((0.3, 0.4))            # 0.5 m away: 2 tanh(1)
    assert np.linalg.norm(near) == pytest.approx(2.0 * math.tanh(1.0))
    assert bearing(near) == pytest.approx(math.atan2(0.4, 0.3))
    assert np.all(pf.attractive((0.0, 0.0)) == 0.0)


def test_repulsion_points_away_and_falls_off_like_one_over_clearance():
    pf = field.PotentialField(repel_gain=1.0, influence_m=1.0)
    r_near = pf.repulsive([(0.4, 0.0)])
    r_far = pf.repulsive([(0.8, 0.0)])
    assert r_near[0] < 0.0 and r_near[1] == pytest.approx(0.0)
    expected = 1.0 / (0.4 - neato.ROBOT_RADIUS_M) - 1.0 / (1.0 - neato.ROBOT_RADIUS_M)
    assert -r_near[0] == pytest.approx(expected)
    assert abs(r_near[0]) > 3 * abs(r_far[0])
    # a point on the left pushes right; beyond the influence radius nothing
    assert pf.repulsive([(0.0, 0.5)])[1] < 0.0
    assert np.all(pf.repulsive([(1.2, 0.0)]) == 0.0)
    assert np.all(pf.repulsive(np.zeros((0, 2))) == 0.0)


def test_repulsion_is_a_mean_not_a_sum_and_ignores_non_finite_points():
    pf = field.PotentialField()
    one = pf.repulsive([(0.5, 0.1)])
    many = pf.repulsive([(0.5, 0.1)] * 7 + [(math.nan, 1.0), (math.inf, 0.0)])
    assert many == pytest.approx(one)


def test_the_original_field_is_the_plain_sum():
    pf = field.PotentialField(break_symmetry=False)
    pts = circle(0.8, 0.3, 0.15)
    f = pf.compute(pts, FAR_GOAL)
    assert f.total == pytest.approx(f.attractive + f.repulsive)


# --- improvement 1: the obstacle dead ahead --------------------------------------------------

def test_an_obstacle_dead_ahead_cancels_the_original_field_sideways():
    pts = circle(0.7, 0.0, 0.15)
    f = field.PotentialField(break_symmetry=False).compute(pts, FAR_GOAL)
    assert abs(f.total[1]) < 1e-9                 # nothing to steer by: straight at it


def test_dead_ahead_symmetry_is_broken_deterministically_toward_more_room():
    pf = field.PotentialField()
    pts = circle(0.7, 0.0, 0.15)
    f1 = pf.compute(pts, FAR_GOAL)
    f2 = pf.compute(pts.copy(), FAR_GOAL)
    assert f1.total == pytest.approx(f2.total)        # same input, same answer
    assert abs(bearing(f1.total)) > math.radians(20.0)
    # with a wall of clutter on the right, it goes left; mirrored, right
    clutter = seg((0.3, -0.9), (1.5, -0.9))
    left = pf.compute(np.vstack((pts, clutter)), FAR_GOAL).total
    right = pf.compute(np.vstack((pts, clutter * [1, -1])), FAR_GOAL).total
    assert left[1] > 0.0 and right[1] < 0.0
    assert field.free_side(clutter, (1.0, 0.0)) == LEFT
    assert field.free_side(clutter * [1, -1], (1.0, 0.0)) == RIGHT
    assert field.free_side(np.zeros((0, 2)), (1.0, 0.0)) == LEFT      # tie: left


def test_a_pinned_side_holds_against_a_slightly_nearer_other_side():
    pf = field.PotentialField()
    pts = circle(0.7, -0.03, 0.15)               # a little right of centre: left is nearer
    free_left = pf.compute(pts, FAR_GOAL).total
    pinned_right = pf.compute(pts, FAR_GOAL, side_hint=RIGHT).total
    assert free_left[1] > 0.0 and pinned_right[1] < 0.0


def test_steering_leaves_a_clear_way_alone_and_refuses_a_gap_narrower_than_the_corridor():
    pf = field.PotentialField()
    f = pf.compute(circle(0.8, 0.8, 0.1), FAR_GOAL)
    assert f.total == pytest.approx(f.attractive + f.repulsive)
    # two posts 0.4 m apart (surface to surface) straight ahead: too narrow for 0.33 m + margins
    gap = np.vstack((circle(0.8, 0.35, 0.15), circle(0.8, -0.35, 0.15)))
    assert pf.blocked(gap, (1.0, 0.0)) is not None
    turned = pf.compute(gap, FAR_GOAL).total
    assert pf.blocked(gap, turned) is None
    assert abs(bearing(turned)) > math.radians(20.0)


def test_final_approach_goes_straight_to_a_goal_whose_way_is_free():
    pf = field.PotentialField()
    beside = circle(0.0, 0.7, 0.15)              # an obstacle to the left, the goal 0.1 m left
    goal = (0.0, 0.1)
    plain = field.PotentialField(break_symmetry=False).compute(beside, goal).total
    assert plain[1] < 0.0                        # tanh left the attraction too weak: pushed away
    f = pf.compute(beside, goal)
    assert bearing(f.total) == pytest.approx(math.pi / 2.0)


# --- improvement 2: local minima -------------------------------------------------------------

def test_progress_monitor_flags_a_stall_only_after_its_window():
    m = field_navigator.ProgressMonitor(window_s=2.0, min_progress_m=0.2)
    assert not any(m.update(0.1 * k, 3.0) for k in range(15))   # 1.4 s: too early to say
    assert any(m.update(0.1 * k, 3.0) for k in range(15, 30))
    m.reset()
    assert not any(m.update(0.1 * k, 3.0 - 0.05 * k) for k in range(60))   # 0.5 m/s progress
    m.update(10.0, 1.0)
    assert not m.update(1.0, 1.0)                # time went backwards: start again


def test_boundary_force_keeps_the_obstacle_on_the_chosen_side():
    wall_right = seg((-1.0, -0.45), (1.0, -0.45))
    ccw = field.boundary_force(wall_right, LEFT)      # obstacle on the right: go forward
    assert ccw[0] > 0.9
    cw = field.boundary_force(wall_right, RIGHT)
    assert cw[0] < -0.9
    too_near = field.boundary_force(seg((-1.0, -0.25), (1.0, -0.25)), LEFT)
    assert too_near[1] > 0.1                         # leans out
    assert field.boundary_force(np.zeros((0, 2)), LEFT) is None


U_TRAP = np.vstack((seg((0.7, 0.6), (1.6, 0.6)), seg((1.6, 0.6), (1.6, -0.6)),
                    seg((1.6, -0.6), (0.7, -0.6))))
U_GOAL = np.array([3.2, 0.0])


def drive(navigator, points_world, goal_world, limit_s=150.0, dt_s=0.1):
    """A tiny kinematic loop: a unicycle that cannot move into the points (it may turn)."""
    law = FieldLaw()
    x = y = yaw = 0.0
    t = 0.0
    min_clearance = math.inf
    while t < limit_s:
        c, s = math.cos(yaw), math.sin(yaw)
        rel = points_world - (x, y)
        local = np.column_stack((c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]))
        goal = np.array(to_local((x, y, yaw), goal_world))
        dist = float(np.hypot(*goal))
        if dist < 0.15:
            return True, t, min_clearance
        state = navigator.update(t, local, goal)
        v, w = law.compute(state.forces.total,
                           field.clearance_ahead(local, state.forces.total), dist)
        nx, ny = x + v * dt_s * c, y + v * dt_s * s
        gap = float(np.min(np.hypot(points_world[:, 0] - nx, points_world[:, 1] - ny)))
        if gap > neato.ROBOT_RADIUS_M:
            x, y = nx, ny
        yaw += w * dt_s
        min_clearance = min(min_clearance, gap - neato.ROBOT_RADIUS_M)
        t += dt_s
    return False, t, min_clearance


def test_the_improved_field_escapes_a_u_shaped_trap_the_original_sticks_in():
    improved = field_navigator.FieldNavigator(field.PotentialField())
    reached, t, clearance = drive(improved, U_TRAP, U_GOAL)
    assert reached, 'improved field did not escape the U trap in %.0f s' % t
    assert improved.escapes >= 1
    assert clearance > 0.05
    original = field_navigator.FieldNavigator(field.PotentialField(break_symmetry=False),
                                              improved=False)
    reached, _, _ = drive(original, U_TRAP, U_GOAL)
    assert not reached


# --- the speed law and the bump reflex --------------------------------------------------------

def test_law_turns_toward_the_force_and_slows_when_it_points_sideways_or_near_things():
    law = FieldLaw(cruise_mps=0.25)
    v, w = law.compute((1.0, 0.0))
    assert v == pytest.approx(0.25) and w == pytest.approx(0.0)
    v_side, w_left = law.compute((1.0, 1.0))
    assert 0.0 < v_side < v and w_left > 0.0
    v_back, w_back = law.compute((-1.0, -0.1))
    assert v_back == 0.0 and w_back < 0.0
    v_near, _ = law.compute((1.0, 0.0), clearance_m=0.1)
    assert 0.0 < v_near < 0.5 * v
    v_goal, _ = law.compute((1.0, 0.0), goal_distance_m=0.2)
    assert v_goal < v
    assert law.compute((math.nan, 0.0)) == (0.0, 0.0)
    assert law.compute((0.0, 0.0)) == (0.0, 0.0)


def test_bump_reflex_backs_off_then_turns_away_from_the_pressed_side():
    r = BumpReaction(backoff_s=0.5, backoff_mps=0.1, turn_s=0.5, turn_radps=1.0)
    assert r.command(0.0) is None
    r.trigger(1.0, neato.Bump(True, False, False, False))     # left front
    assert r.command(1.2) == (-0.1, 0.0)
    v, w = r.command(1.7)
    assert v == 0.0 and w < 0.0                                # turns right
    assert r.command(2.1) is None
    r.release()
    r.trigger(3.0, neato.Bump(False, False, False, True))     # right side: turn left
    r.trigger(3.2, neato.Bump(True, False, False, False))     # ignored while backing off
    assert r.command(3.7)[1] > 0.0
    r.release()
    r.trigger(5.0, neato.Bump(True, False, True, False), free_side=RIGHT)   # both: free side
    assert r.command(5.7)[1] < 0.0
    assert r.count == 3


def test_bump_reflex_ignores_a_stuck_switch_until_it_releases():
    r = BumpReaction(backoff_s=0.5, backoff_mps=0.1, turn_s=0.5, turn_radps=1.0, stuck_s=3.0)
    stuck = neato.Bump(True, False, False, False)
    commands = []
    for i in range(60):                                        # 6 s of a 10 Hz loop, held
        t = 10.0 + 0.1 * i
        r.trigger(t, stuck)
        commands.append(r.command(t))
    assert commands[0] == (-0.1, 0.0)                          # a real contact, first
    assert not r.stuck(12.9) and r.stuck(13.0)
    assert all(c is None for c in commands[30:])               # then ignored, not spinning
    r.release()
    assert not r.stuck(16.0) and r.command(16.0) is None
    r.trigger(17.0, stuck)                                     # a new contact: a new reaction
    assert r.command(17.1) == (-0.1, 0.0)


# --- real data -------------------------------------------------------------------------------

def bag_scans(path):
    if not os.path.exists(path):
        pytest.skip('real recording %s not found (set WARMUP_BAGS to the bags folder)' % path)
    rosbag = pytest.importorskip('rosbag')
    with rosbag.Bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=['/scan']):
            yield neato.scan_from_msg(msg)


def test_field_on_every_scan_of_the_obstacle_recording():
    pf = field.PotentialField()
    nav = field_navigator.FieldNavigator(field.PotentialField())
    scans = away = pushed = 0
    for k, scan in enumerate(bag_scans(OBSTACLE_BAG)):
        scans += 1
        f = pf.compute(scan.xy, FAR_GOAL)
        assert all(np.all(np.isfinite(v)) for v in f), 'scan %d: forces not finite' % k
        state = nav.update(0.2 * k, scan.xy, FAR_GOAL)
        assert np.all(np.isfinite(state.forces.total))
        v, w = FieldLaw().compute(state.forces.total, field.clearance_ahead(scan.xy, f.total))
        assert math.isfinite(v) and math.isfinite(w)
        nearest, _ = field.nearest_point(scan.xy)
        if np.linalg.norm(f.repulsive) > 0.0:
            pushed += 1
            away += float(np.dot(f.repulsive, nearest)) < 0.0
    assert scans > 200
    assert pushed > 0.5 * scans
    # the mean push of all near returns points away from the nearest one almost always
    assert away >= 0.95 * pushed, '%d of %d' % (away, pushed)


# --- the controller's params and its launch file ------------------------------------------

def test_param_defaults_are_valid_and_the_launch_file_passes_the_same_defaults():
    import xml.etree.ElementTree as ET
    rospy = pytest.importorskip('rospy')  # noqa: F841  (the controller module imports it)
    from warmup_project.controllers.obstacle_avoid import ObstacleAvoid
    from warmup_project.params import read_params
    p = read_params(ObstacleAvoid.PARAMS, lambda name, default: default)
    assert p.method == 'planner' and p.goal_tolerance_m == pytest.approx(0.1)
    assert (p.goal_x, p.goal_y) == (3.5, 0.0)            # worlds/obstacles.yaml's goal
    defaults = {q.name: q.default for q in ObstacleAvoid.PARAMS}
    launch = ET.parse(os.path.join(ROOT, 'launch', 'obstacle_avoid.launch')).getroot()
    args = {a.get('name'): a.get('default') for a in launch.findall('arg')}
    node = [n for n in launch.findall('node') if n.get('type') == 'obstacle_avoid'][0]
    passed = [q.get('name') for q in node.findall('param')]
    assert passed, 'the launch file passes no params'
    for name in passed:
        if name in defaults:
            want = defaults[name]
            got = args[name]
            if isinstance(want, bool):
                assert got.lower() == str(want).lower(), name
            elif isinstance(want, str):
                assert got == want, name
            else:
                assert float(got) == pytest.approx(float(want)), name
