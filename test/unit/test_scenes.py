"""The evaluator's scene generators, free-space grid and summary (no simulation run here)."""
import json
import math
import os

import pytest

from warmup_project.evaluate import cli, report
from warmup_project.evaluate.families import FAMILIES, generate
from warmup_project.evaluate.families.common import path_clearance, segments_of
from warmup_project.evaluate.families.obstacles import PASS_MARGIN_M
from warmup_project.evaluate.families.square import SWEEP_MARGIN_M
from warmup_project.evaluate.grid import FreeGrid
from warmup_project.evaluate.scene import load_scene
from warmup_project.neato import ROBOT_RADIUS_M
from warmup_project.world import load_world

EVERY_FAMILY = [(b, f) for b in sorted(FAMILIES) for f in sorted(FAMILIES[b])]


@pytest.mark.parametrize('behaviour,family', EVERY_FAMILY)
def test_scenes_are_worlds_the_simulator_opens_and_the_same_for_a_seed(tmp_path, behaviour,
                                                                       family):
    scenes = generate(behaviour, family, 7, 3)
    again = generate(behaviour, family, 7, 3)
    for s, t in zip(scenes, again):
        path = s.write(str(tmp_path / 'a'))
        t.write(str(tmp_path / 'b'))
        with open(path) as f, open(str(tmp_path / 'b' / os.path.basename(path))) as g:
            assert f.read() == g.read()
        world = load_world(path)            # what `sim.launch world:=PATH` does
        loaded = load_scene(path)
        assert loaded.behaviour == behaviour and loaded.family == family
        assert loaded.duration_s == s.duration_s and loaded.params == s.params
        assert loaded.sim == s.sim
        assert len(world.segments) == len(s.world().segments)
    other = generate(behaviour, family, 8, 3)       # another seed, other scenes
    assert [(s.world_data, s.events) for s in other] != [(s.world_data, s.events)
                                                         for s in scenes]


@pytest.mark.parametrize('family', sorted(set(FAMILIES['obstacles']) - {'unreachable'}))
def test_every_obstacle_scene_is_passable_for_the_robot(family):
    for s in generate('obstacles', family, 2, 5):
        world = s.world()
        goal = (s.params['goal_x'], s.params['goal_y'])
        grid = FreeGrid(world.segments, world.obstacles, inflate_m=ROBOT_RADIUS_M + PASS_MARGIN_M,
                        include=[(0, 0), goal])
        length = grid.shortest_path_m((0.0, 0.0), goal)
        assert length is not None
        assert length >= math.hypot(*goal) - 0.1
        assert s.extra['shortest_path_m'] == pytest.approx(length, rel=0.05)


def test_every_unreachable_scene_is_shut_even_to_the_bare_body():
    kinds = set()
    for s in generate('obstacles', 'unreachable', 2, 12):
        world = s.world()
        goal = (s.params['goal_x'], s.params['goal_y'])
        grid = FreeGrid(world.segments, world.obstacles, inflate_m=ROBOT_RADIUS_M,
                        include=[(0, 0), goal])
        assert grid.shortest_path_m((0.0, 0.0), goal) is None
        assert grid.free[grid.cell((0.0, 0.0))]                     # the start is free
        assert s.extra == {'unreachable': True}
        kinds.add(s.comment.split(': ')[1])
    assert len(kinds) == 3, kinds            # a closed box, a narrow doorway, inside an obstacle


@pytest.mark.parametrize('family', sorted(FAMILIES['square']))
def test_every_square_clears_the_walls_and_the_clutter(family):
    for s in generate('square', family, 2, 10):
        world = s.world()
        sweep = path_clearance(s.extra['square_path'], world.segments, world.obstacles)
        assert sweep >= ROBOT_RADIUS_M + SWEEP_MARGIN_M - 1e-3


def test_wall_rooms_have_the_features_the_issue_asks_for():
    scenes = generate('wall', 'rooms', 1, 40)
    walls = [len(s.world().segments) for s in scenes]
    assert min(walls) >= 6 and max(walls) >= 10     # 11 and 12 walls rarely fit a track
    assert any('gap' in s.comment for s in scenes)
    assert any('fits between' in s.comment for s in scenes)
    assert any('too narrow' in s.comment for s in scenes)
    distances = [s.params['distance_m'] for s in scenes]
    assert min(distances) >= 0.3 and max(distances) <= 1.0


def test_the_grid_finds_the_way_round_and_knows_a_closed_room():
    wall = [(1.0, -1.0, 1.0, 1.0)]          # a wall across, 2 m long
    grid = FreeGrid(wall, [], bounds=(-1.0, -3.0, 3.0, 3.0))
    around = grid.shortest_path_m((0.0, 0.0), (2.0, 0.0))
    assert around is not None and around > 2.0 + 1.0
    closed = segments_of([[[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]])
    grid = FreeGrid(closed, [], bounds=(-2.0, -2.0, 3.0, 2.0))
    assert grid.shortest_path_m((0.0, 0.0), (2.0, 0.0)) is None


def test_the_widest_way_is_the_doorway_s_room_for_the_body():
    # a wall across at x = 1 with a 0.5 m doorway and a 1.0 m one far off: the widest way is the
    # wide door, which leaves (1.0 / 2 - radius); with the wide door shut, the narrow one's
    # (0.5 / 2 - radius), to within the grid's cells
    def wall(doors):
        segs, y = [], -3.0
        for lo, hi in doors:
            segs.append((1.0, y, 1.0, lo))
            y = hi
        return segs + [(1.0, y, 1.0, 3.0)]
    narrow = FreeGrid(wall([(-0.25, 0.25)]), [], bounds=(-1.0, -3.0, 3.0, 3.0))
    both = FreeGrid(wall([(-0.25, 0.25), (1.5, 2.5)]), [], bounds=(-1.0, -3.0, 3.0, 3.0))
    cells = narrow.cell_m
    assert narrow.widest_clearance_m((0.0, 0.0), (2.0, 0.0)) == pytest.approx(
        0.25 - ROBOT_RADIUS_M, abs=cells)
    assert both.widest_clearance_m((0.0, 0.0), (2.0, 0.0)) == pytest.approx(
        0.5 - ROBOT_RADIUS_M, abs=cells)
    closed = segments_of([[[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]])
    shut = FreeGrid(closed, [], bounds=(-2.0, -2.0, 3.0, 2.0))
    assert shut.widest_clearance_m((0.0, 0.0), (2.0, 0.0)) < 0.0     # through the wall only


def test_wilson_interval():
    lo, hi = report.wilson_interval(200, 200)
    assert hi == pytest.approx(1.0) and 0.98 < lo < 0.985
    lo, hi = report.wilson_interval(0, 10)
    assert lo == 0.0 and 0.25 < hi < 0.35
    lo, hi = report.wilson_interval(50, 100)
    assert lo == pytest.approx(1.0 - hi)


def _result(name, ok, closure):
    return {'name': name, 'behaviour': 'square', 'family': 'open', 'method': 'default',
            'seed': 1, 'success': ok, 'why': [] if ok else ['closure'], 'figures':
            {'closure_error_m': closure, 'touches': 0}, 'extra': {}, 'path': [[0, 0, 0]],
            'person': [], 'sim_s': 20.0, 'wall_s': 0.1, 'world': None}


def test_the_summary_counts_rates_and_lists_every_failure(tmp_path):
    results = [_result('a', True, 0.01), _result('b', True, 0.02), _result('c', False, 0.09)]
    text = report.write_summary(str(tmp_path), 'square', results, 'evaluate square')
    data = json.load(open(str(tmp_path / 'summary.json')))
    row = data['rows']['open/default']
    assert row['n'] == 3 and row['successes'] == 2 and row['failures'] == ['c']
    assert row['figures']['closure_error_m']['median'] == 0.02
    assert '`c`' in text and '66.7 %' in text


def test_bad_arguments_are_refused_with_a_message(capsys, tmp_path):
    for argv in (['square', '--family', 'nope'], ['square', '--n', '0'],
                 ['wall', '--method', 'baseline'], ['nope'],
                 ['obstacles', '--method', 'field', '--method', 'field'],
                 ['square', '--scenes', str(tmp_path)],        # a folder with no scene in it
                 ['square', '--out', str(_a_file(tmp_path))],  # a file, not a folder
                 ['square', '--results', str(tmp_path)],       # a folder, not a file
                 ['square', '--results', str(tmp_path / 'no' / 'results.md')],
                 ['square', '--section', 'eval-square-fresh'],  # a section of no document
                 ['square', '--results', str(tmp_path / 'r.md'), '--section', 'eval-square-a b'],
                 ['square', '--results', str(tmp_path / 'r.md'), '--section', 'eval-wall-fresh'],
                 ['square', '--results', str(tmp_path / 'r.md'), '--section', 'bench-sim']):
        with pytest.raises(SystemExit) as err:
            cli.parse_args(argv)
        assert err.value.code == 2
    assert 'error' in capsys.readouterr().err


def _a_file(folder):
    path = folder / 'a_file'
    path.write_text('not a folder\n')
    return path


def test_a_scene_that_cannot_be_run_is_a_failure_listed_and_the_summary_is_written(tmp_path):
    """A broken world (the robot inside an obstacle) and a task without its world: each is a
    failure of its own, and the others' results and the summary are still written."""
    scenes = tmp_path / 'scenes'
    good = generate('square', 'open', 7, 1)[0]
    good.write(str(scenes))
    broken = generate('square', 'open', 7, 1)[0]
    broken.name = 'broken'
    robot = broken.world_data['robot']
    broken.world_data = dict(broken.world_data,
                             obstacles=[{'x': robot['x'], 'y': robot['y'], 'r': 0.1}])
    broken.write(str(scenes))
    orphan = generate('square', 'open', 7, 1)[0]
    orphan.name = 'orphan'
    os.remove(orphan.write(str(scenes)))        # its task file alone
    out = tmp_path / 'out'
    assert cli.main(['square', '--scenes', str(scenes), '--out', str(out), '--jobs', '1']) == 0
    data = json.load(open(str(out / 'summary.json')))
    by_name = {r['name']: r for r in data['results']}
    assert by_name[good.name]['success']
    for name in ('broken', 'orphan'):
        assert not by_name[name]['success'] and 'crashed' in by_name[name]['why'][0]


def test_a_fresh_seed_goes_into_its_own_section_beside_the_tuned_one(tmp_path):
    scenes = tmp_path / 'scenes'
    generate('square', 'open', 7, 1)[0].write(str(scenes))
    doc = tmp_path / 'results.md'
    doc.write_text('# results\n\n<!-- BEGIN bench-sim -->\nsim\n<!-- END bench-sim -->\n')
    run = ['square', '--scenes', str(scenes), '--jobs', '1', '--results', str(doc)]
    assert cli.main(run + ['--out', str(tmp_path / 'tuned')]) == 0
    assert cli.main(run + ['--out', str(tmp_path / 'fresh'), '--section', 'eval-square-fresh']) == 0
    text = doc.read_text()
    # right after the tuned section
    between = text.split('<!-- END eval-square -->')[1].split('<!-- BEGIN eval-square-fresh -->')[0]
    assert between.strip() == ''
    for section, heading, out in (('eval-square', '## square\n', 'tuned'),
                                  ('eval-square-fresh', '## square (eval-square-fresh)\n', 'fresh')):
        body = text.split('<!-- BEGIN %s -->' % section)[1].split('<!-- END %s -->' % section)[0]
        assert heading in body and os.path.join(str(tmp_path), out, 'summary.md') in body


def test_scene_files_are_replaced_whole_never_seen_half_written(tmp_path):
    """Each method's job writes its scene again while another job may be reading it: the file
    is written beside and renamed over, so no reader meets a truncated one."""
    scene = generate('person', 'walk', 7, 1)[0]
    path = scene.write(str(tmp_path))
    first = open(path).read()
    scene.write(str(tmp_path))
    assert open(path).read() == first
    assert sorted(os.listdir(str(tmp_path))) == sorted(
        [os.path.basename(path), scene.name + '.task.yaml'])      # no temporary file left


def _fast_recorder(estimate_off_s=(), estimate_none_s=(), far_s=()):
    """A fast walker's recording at 5 Hz for 20 s: the person 1 m ahead of the robot (3 m
    in far_s), the follower's estimate on them except in the given spans."""
    from warmup_project.evaluate.episode import _Recorder
    rec = _Recorder()
    inside = lambda t, spans: any(a <= t < b for a, b in spans)    # noqa: E731
    for i in range(100):
        t = round(0.2 * i, 3)
        gap = 3.0 if inside(t, far_s) else 1.0
        rec.path.append([t, 0.1 * t, 0.0])
        rec.person.append([t, 0.1 * t + gap, 0.0])
        if inside(t, estimate_none_s):
            rec.estimate.append([t, None, None])
        elif inside(t, estimate_off_s):
            rec.estimate.append([t, 0.1 * t + gap, 1.0])            # on something 1 m aside
        else:
            rec.estimate.append([t, 0.1 * t + gap + 0.05, 0.0])
    return rec


def test_a_fast_walker_is_judged_on_the_track_while_within_reach():
    from warmup_project.evaluate.episode import _track_figures
    kept = _track_figures(None, _fast_recorder())
    assert kept == {'track_losses': 0, 'track_share': 1.0}
    # off the person for 3 s, and no estimate for 3 s: two losses
    lost = _track_figures(None, _fast_recorder(estimate_off_s=[(2.0, 5.0)],
                                               estimate_none_s=[(10.0, 13.0)]))
    assert lost['track_losses'] == 2 and lost['track_share'] == pytest.approx(0.7)
    # a second's glimpse of something else is no loss (score.LOSS_S)
    assert _track_figures(None, _fast_recorder(estimate_off_s=[(2.0, 3.0)]))['track_losses'] == 0
    # out of reach (3 m away, beyond the follower's window), nothing is judged
    far = _track_figures(None, _fast_recorder(estimate_none_s=[(2.0, 8.0)], far_s=[(2.0, 8.0)]))
    assert far['track_losses'] == 0


def test_finding_a_fast_walker_at_the_start_is_no_loss_but_never_finding_them_is():
    from warmup_project.evaluate.episode import _track_figures
    found_late = _track_figures(None, _fast_recorder(estimate_none_s=[(0.0, 2.6)]))
    assert found_late['track_losses'] == 0 and found_late['track_share'] == 1.0
    never = _track_figures(None, _fast_recorder(estimate_none_s=[(0.0, 20.0)]))
    assert never['track_losses'] == 1 and never['track_share'] == 0.0
    # found 6 s in, 3 s after the person's wait to be found ended: that search is a loss
    late = _track_figures(None, _fast_recorder(estimate_none_s=[(0.0, 6.0)]))
    assert late['track_losses'] == 1


def _pausing_recorder(gap_at_pause_m, last_stop_s=None):
    """A fast walker at 5 Hz: waits 3 s at the start (the robot 1 m behind), walks 4 s, pauses
    3 s with the robot gap_at_pause_m behind, walks on 2 s; with last_stop_s, the run ends
    instead in a stop of that long, from 7 s."""
    from warmup_project.evaluate.episode import _Recorder
    rec = _Recorder()
    x = 1.0
    end_s = 12.0 if last_stop_s is None else 7.0 + last_stop_s
    for i in range(int(round(end_s / 0.2))):
        t = round(0.2 * i, 3)
        walking = 3.0 <= t < 7.0 or (t >= 10.0 and last_stop_s is None)
        x += 0.08 if walking else 0.0
        gap = gap_at_pause_m if t >= 7.0 and (t < 10.0 or last_stop_s) else 1.0
        rec.person.append([t, x, 0.0])
        rec.path.append([t, x - gap, 0.0])
    return rec


def test_a_fast_walker_pause_counts_but_the_wait_to_be_found_does_not():
    from warmup_project.evaluate.episode import _pause_figures
    assert _pause_figures(None, None, _pausing_recorder(0.8)) == {'pauses': 1, 'pauses_closed': 1}
    assert _pause_figures(None, None, _pausing_recorder(1.5)) == {'pauses': 1, 'pauses_closed': 0}


def test_a_fast_walker_last_stop_at_the_end_of_the_run_is_a_pause_too():
    # once it has lasted as long as the family's shortest pause: a run that ends a second
    # into the last stop has given the robot no time to close in
    from warmup_project.evaluate.episode import _pause_figures
    from warmup_project.evaluate.families.person import FAST_PAUSE_S
    long_stop = FAST_PAUSE_S[0] + 1.0
    assert _pause_figures(None, None, _pausing_recorder(0.8, long_stop)) == {
        'pauses': 1, 'pauses_closed': 1}
    assert _pause_figures(None, None, _pausing_recorder(1.5, long_stop)) == {
        'pauses': 1, 'pauses_closed': 0}
    assert _pause_figures(None, None, _pausing_recorder(1.5, FAST_PAUSE_S[0] - 2.0)) == {
        'pauses': 0, 'pauses_closed': 0}


def test_following_another_walker_is_counted_once_it_lasts():
    from warmup_project.evaluate.episode import _other_figures
    # the other walker 1 m beside the person all along; the follower on them for 0.6 s
    # (a glimpse) and later for 3 s (it followed them)
    rec = _fast_recorder(estimate_off_s=[(2.0, 2.6), (10.0, 13.0)])
    rec.others = [[p[0], [[p[1], 1.0]]] for p in rec.person]
    figures = _other_figures(rec)
    assert figures['on_other'] == 1
    assert figures['on_other_s'] == pytest.approx(3.6)


def test_the_distractor_scenes_cross_the_robots_view_of_the_person():
    from warmup_project.evaluate.families import generate
    for scene in generate('person', 'distractor', 1, 10):
        world = scene.world()
        assert len(world.others) == 1 and world.person is not None
        start, person = world.robot_start, world.person.path[0]
        walk = world.others[0].path
        # the first leg of the walk crosses the line from the robot through the person
        a, b = walk[0], walk[1]
        side = lambda p: ((person[0] - start.x) * (p[1] - start.y) -      # noqa: E731
                          (person[1] - start.y) * (p[0] - start.x))
        assert side(a) * side(b) < 0.0
        assert math.hypot(a[0] - start.x, a[1] - start.y) >= 1.0


def test_two_moments_off_at_the_edge_of_reach_are_no_loss_of_the_time_between():
    from warmup_project.evaluate.episode import _track_figures
    rec = _fast_recorder(estimate_off_s=[(4.0, 4.2), (15.8, 16.0)], far_s=[(4.2, 15.8)])
    assert _track_figures(None, rec)['track_losses'] == 0
    # but a loss the person steps in and out of reach through is one loss
    flicker = [(4.0 + 2.0 * k + 1.5, 4.0 + 2.0 * k + 2.0) for k in range(5)]
    rec = _fast_recorder(estimate_off_s=[(4.0, 14.0)], far_s=flicker)
    assert _track_figures(None, rec)['track_losses'] == 1


def _figures(**kw):
    f = {'touches': 0, 'closure_error_m': 0.0, 'path_length_m': 0.0, 'duration_s': 60.0,
         'wall_within_band_fraction': 1.0}
    f.update(kw)
    return f


def _square_figures(scene, **kw):
    from warmup_project.controllers.drive_square import DriveSquare
    from warmup_project.evaluate.episode import _param
    side_m = _param(scene, DriveSquare, 'side_m')
    return _figures(sides_m=[side_m] * 4, corners_deg=[90.0] * 4, **kw)


def test_a_square_never_driven_and_a_wall_follower_that_stops_are_failures():
    """Both once passed: a robot standing still closes its square perfectly, and a follower
    that stops after a metre is in band on every straight it drove."""
    from warmup_project.evaluate.episode import _judge_square, _judge_wall
    square = generate('square', 'open', 7, 1)[0]
    assert _judge_square(square, _square_figures(square, path_length_m=4.1), {}, None,
                         None) == []
    assert _judge_square(square, _square_figures(square, path_length_m=0.0), {}, None, None)
    wall = generate('wall', 'rooms', 7, 1)[0]
    assert _judge_wall(wall, _figures(path_length_m=9.0), {}, None, None) == []
    why = _judge_wall(wall, _figures(path_length_m=0.8), {}, None, None)
    assert why and 'drove 0.80 m' in why[0]


class _Msg(object):
    def __init__(self, data):
        self.data = data


class _Runner(object):
    def __init__(self, states):
        self.io = type('IO', (), {})()
        self.io.published = {'fsm/state': [(t, _Msg(s)) for t, s in states]}


def test_a_press_after_the_machine_aborted_is_a_failure_not_ignored():
    from warmup_project.evaluate.episode import _judge_fsm
    scene = generate('fsm', 'bumps', 7, 1)[0]
    presses = [float(e['at_s']) for e in scene.events if e.get('press_bump')]
    runner = _Runner([(0.0, 'PERSON_FOLLOW'), (presses[0] - 1.0, 'ABORTED')])
    rec = type('Rec', (), {'path': [], 'estimate': [], 'person': []})()
    why = _judge_fsm(scene, {}, {}, runner, rec)
    assert why and 'ABORTED' in why[0]


def test_the_person_and_the_passer_by_never_walk_into_each_other():
    # in the simulator, with the robot standing at its start, the two walk their paths and
    # stay MEET_M apart (centre to centre), as people passing each other do: two people in
    # one place are one cluster that no tracker can part
    from warmup_project.evaluate.families.person import MEET_M
    from warmup_project.sim.core import SimCore
    for scene in generate('person', 'distractor', 1, 10):
        core = SimCore({'seed': 1}, scene.world())
        closest = math.inf
        while core.now_s < scene.duration_s:
            core.step(wanted=())
            other = core.others[0]
            closest = min(closest, math.hypot(other.x - core.person.x, other.y - core.person.y))
        assert closest >= MEET_M, scene.name


def test_a_drive_out_and_back_or_a_smaller_square_is_no_square():
    # both close, and are as long as the square: the judge looks at the shape too
    from warmup_project.evaluate.episode import _judge_square
    square = generate('square', 'open', 7, 1)[0]
    f = _square_figures(square, path_length_m=4.1)
    side_m = f['sides_m'][0]
    out_and_back = dict(f, sides_m=[2.0 * side_m, 2.0 * side_m], corners_deg=[180.0])
    why = _judge_square(square, out_and_back, {}, None, None)
    assert any('sides' in w for w in why) and any('corners' in w for w in why)
    smaller = dict(f, sides_m=[0.9 * side_m] * 4)
    assert any('sides' in w for w in _judge_square(square, smaller, {}, None, None))
    # a square fitted a quarter turn off straight on ends with half a turn back to the start
    # heading (square_fit), or none: that last turn is no corner of the shape
    for last in (180.0, 0.0):
        fitted = dict(f, corners_deg=[90.0, 90.0, 90.0, last])
        assert _judge_square(square, fitted, {}, None, None) == []


def _fsm_recorder(duration_s, square=None):
    """The person still, the follower on them, the robot still but for a square of side_m
    driven from t0 to t1 (square: (t0, t1, side_m)), closed where it began."""
    samples = []
    for k in range(int(duration_s / 0.2) + 1):
        t, x, y = round(0.2 * k, 3), 0.0, 0.0
        if square is not None and square[0] <= t <= square[1]:
            u = 4.0 * (t - square[0]) / (square[1] - square[0])     # 0..4 round the square
            side, f = min(int(u), 3), u - min(int(u), 3)
            corners = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
            (ax, ay), (bx, by) = corners[side], corners[side + 1]
            x, y = square[2] * (ax + f * (bx - ax)), square[2] * (ay + f * (by - ay))
        samples.append([t, x, y])
    person = [[t, 0.8, 0.0] for t, _, _ in samples]
    return type('Rec', (), {'path': samples, 'estimate': person, 'person': person})()


def test_a_press_the_machine_ignored_is_not_covered_by_a_later_cycle():
    from warmup_project.evaluate import episode
    scene = generate('fsm', 'bumps', 7, 1)[0]
    presses = [float(e['at_s']) for e in scene.events if e.get('press_bump')]
    assert len(presses) >= 2
    # the first press gets no answer; the second starts the only square, 10 s long
    later = presses[1]
    side_m = episode._square_param(scene, 'side_m')
    assert episode._square_param(scene, 'sides') == 4
    runner = _Runner([(0.0, 'PERSON_FOLLOW'), (later + 0.1, 'DRIVE_SQUARE'),
                      (later + 10.0, 'PERSON_FOLLOW')])
    rec = _fsm_recorder(scene.duration_s, (later + 0.1, later + 10.0, side_m))
    why = episode._judge_fsm(scene, {}, {}, runner, rec)
    assert any('press at %.1f s: then DRIVE_SQUARE' % presses[0] in w for w in why)
    assert not any('press at %.1f s' % later in w for w in why)    # its own square counts


def test_a_machine_stuck_in_its_square_does_not_excuse_the_presses_it_ignores():
    from warmup_project.evaluate import episode
    scene = generate('fsm', 'bumps', 7, 1)[0]
    presses = [float(e['at_s']) for e in scene.events if e.get('press_bump')]
    runner = _Runner([(0.0, 'PERSON_FOLLOW'), (presses[0] - 2.0, 'DRIVE_SQUARE')])
    why = episode._judge_fsm(scene, {}, {}, runner, _fsm_recorder(scene.duration_s))
    assert any('never ended in PERSON_FOLLOW' in w for w in why)


def test_an_obstacle_run_that_gives_up_near_the_goal_is_a_failure():
    from warmup_project.evaluate.episode import _judge_obstacles
    scene = generate('obstacles', 'round', 7, 1)[0]
    f = _figures(final_goal_distance_m=0.15, min_clearance_m=0.2, path_length_m=4.0)
    assert _judge_obstacles(scene, f, {'outcome': 'done'}, None, None) == []
    for outcome in ('aborted', 'preempted'):
        why = _judge_obstacles(scene, f, {'outcome': outcome}, None, None)
        assert why and 'not done' in why[0]


def test_flicking_onto_the_passer_by_in_short_stretches_is_following_them():
    from warmup_project.evaluate.episode import _judge_person
    scene = generate('person', 'distractor', 7, 1)[0]
    person, others, estimate = [], [], []
    for k in range(300):                    # 60 s at 5 Hz; on the other 0.8 s of every 1.2 s
        t = round(0.2 * k, 3)
        on_other = k % 6 < 4
        person.append([t, 1.0, 0.0])
        others.append([t, [[1.0, 2.0]]])
        estimate.append([t, 1.0, 2.0] if on_other else [t, 1.0, 0.0])
    rec = type('Rec', (), {'path': [], 'estimate': estimate, 'person': person,
                           'others': others})()
    extra = {}
    why = _judge_person(scene, _figures(person_within_band_fraction=1.0), extra, None, rec)
    assert extra['on_other'] == 0            # no stretch over a second...
    assert any('followed another walker' in w for w in why)   # ...but 40 s in all


def test_person_scenes_run_with_the_robots_persistent_dropouts(tmp_path):
    # issue 11: the real laser misses the same beams of a wall scan after scan; the person
    # scenes ask neato_sim for that model, in their task file, and the runner applies it
    from warmup_project.evaluate import episode
    from warmup_project.evaluate.lockstep import Lockstep
    for family in sorted(FAMILIES['person']):
        scene = generate('person', family, 7, 1)[0]
        assert scene.sim == {'dropouts': 'surface'}
        loaded = load_scene(scene.write(str(tmp_path)))
        assert loaded.sim == scene.sim
        with open(loaded.world_path) as f:
            assert 'dropouts:=surface' in f.read()      # the hint for sim.launch
    made = []
    real = Lockstep.__init__

    def spy(self, *args, **kwargs):
        real(self, *args, **kwargs)
        made.append(self)
    try:
        Lockstep.__init__ = spy
        episode.run_scene(generate('person', 'walk', 7, 1)[0], seed=7)
        episode.run_scene(generate('person', 'walk', 7, 1)[0], seed=7,
                          sim_params={'dropouts': 'per_scan'})   # the caller's own win
    finally:
        Lockstep.__init__ = real
    assert [r.core.laser.dropouts for r in made] == ['surface', 'per_scan']
