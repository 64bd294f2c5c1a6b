"""The behaviours judged in lockstep on many scenes: the statistics that used to take the
rostests five seeds each, and more (the evaluator issue's targets).

Each behaviour runs on scenes drawn by the evaluator's generators with TEST_SEED (fixed, so a
failure here is a regression, not bad luck), on the worlds of its rostest over five noise
seeds, and ObstacleAvoid on the 20 committed fields of worlds/fields/. Two jobs at a time.

Where a behaviour meets the issue's target, the test asserts the target. Where it does not
yet, it asserts the floor it reaches today (FLOOR), so that nothing gets worse, and the
evaluator's summary (`make eval`, doc/results.md) says what still fails.
"""
import multiprocessing
import os

import pytest
import yaml

from warmup_project.evaluate.episode import run_scene
from warmup_project.evaluate.families import generate
from warmup_project.evaluate.scene import Scene, load_scene
from warmup_project.world import resolve_world_path

TEST_SEED = 11
NOISE_SEEDS = (1, 2, 3, 4, 5)
FIELDS = 20
JOBS = 2
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _run(job):
    scene, seed = job
    return run_scene(scene, seed=seed)


def run_all(jobs):
    with multiprocessing.get_context('fork').Pool(JOBS) as pool:
        return pool.map(_run, jobs)


def share(results):
    return sum(1 for r in results if r['success']) / float(len(results))


def report(results):
    return '; '.join('%s seed %d: %s' % (r['name'], r['seed'], ', '.join(r['why']))
                     for r in results if not r['success'])


def world_scene(name, behaviour, duration_s, params=None, score=None):
    with open(resolve_world_path(name)) as f:
        world = yaml.safe_load(f)
    return Scene(name, behaviour, 'rostest', world, duration_s, params, score)


def test_square_closes_in_every_scene_and_on_every_seed():
    scenes = [s for f in ('open', 'near_wall', 'clutter')
              for s in generate('square', f, TEST_SEED, 3)]
    empty = world_scene('empty', 'square', 40.0, {'side_m': 1.0},
                        {'task': 'square', 'side_m': 1.0})
    results = run_all([(s, TEST_SEED) for s in scenes] + [(empty, n) for n in NOISE_SEEDS])
    assert share(results) == 1.0, report(results)


WALL_ROOMS = 20
WALL_SHARE = 0.95           # the target: rooms in the band (95 % of the samples)
CORRIDOR_BAND = 0.95        # the corridor's samples within 5 cm (0.98 to 1.0 over five seeds)


def test_wall_following_in_rooms_and_in_the_corridor():
    rooms = generate('wall', 'rooms', TEST_SEED, WALL_ROOMS)
    corridor = world_scene('corridor', 'wall', 60.0, {'distance_m': 0.5},
                           {'task': 'wall', 'distance_m': 0.5})
    results = run_all([(s, TEST_SEED) for s in rooms] + [(corridor, n) for n in NOISE_SEEDS])
    assert all(r['figures']['touches'] == 0 for r in results), report(results)
    bands = [r['figures']['wall_within_band_fraction'] for r in results[len(rooms):]]
    assert min(bands) >= CORRIDOR_BAND, bands
    assert share(results[:len(rooms)]) >= WALL_SHARE, report(results[:len(rooms)])


PERSON_SHARE = 0.95         # the target: scenes in the band (11 of 11 today)


def test_person_following_keeps_the_band():
    scenes = [s for f in ('walk', 'close', 'furniture') for s in generate('person', f,
                                                                          TEST_SEED, 2)]
    person = world_scene('person', 'person', 60.0, score={'task': 'person'})
    results = run_all([(s, TEST_SEED) for s in scenes] + [(person, n) for n in NOISE_SEEDS])
    assert all(r['figures']['touches'] == 0 for r in results), report(results)
    assert share(results[len(scenes):]) == 1.0, report(results[len(scenes):])
    assert share(results) >= PERSON_SHARE, report(results)


DISTRACTOR_FLOOR = 0.75     # distractor scenes that pass today: 4 of 4 of this seed, 85 of
                            # 100 on fresh seeds (target 0.95; a passer-by taken for the
                            # person while the person goes unseen: see doc/results.md)


def test_person_following_with_a_passer_by_does_no_worse_than_today():
    scenes = generate('person', 'distractor', TEST_SEED, 4)
    results = run_all([(s, TEST_SEED) for s in scenes])
    assert share(results) >= DISTRACTOR_FLOOR, report(results)


FIELD_SHARE = 0.95          # the committed fields' acceptance (it was 19 of 20 in ROS)


def test_obstacle_avoidance_on_the_committed_fields():
    jobs = []
    for i in range(1, FIELDS + 1):
        name = 'field_%02d' % i
        with open(os.path.join(ROOT, 'worlds', 'fields', name + '.yaml')) as f:
            world = yaml.safe_load(f)
        with open(os.path.join(ROOT, 'worlds', 'fields', 'goals', name + '.yaml')) as f:
            goal = yaml.safe_load(f)
        jobs.append((Scene(name, 'obstacles', 'committed', world, 60.0,
                           dict(goal, goal_tolerance_m=0.1), dict(goal, task='goal')), i))
    results = run_all(jobs)
    assert share(results) >= FIELD_SHARE, report(results)


OBSTACLE_SCENES = 3         # of each family: round, clutter, barn and unreachable


def test_obstacle_avoidance_arrives_in_every_family_and_stops_where_no_way_exists():
    scenes = [s for f in ('round', 'clutter', 'barn', 'unreachable')
              for s in generate('obstacles', f, TEST_SEED, OBSTACLE_SCENES)]
    results = run_all([(s, TEST_SEED) for s in scenes])
    assert share(results) == 1.0, report(results)
    assert all(r['extra']['outcome'] == 'unreachable' for r in results
               if r['family'] == 'unreachable')


def test_the_state_machine_completes_every_cycle():
    results = run_all([(s, TEST_SEED) for s in generate('fsm', 'bumps', TEST_SEED, 3)])
    assert share(results) == 1.0, report(results)
    assert sum(r['extra']['cycles'] for r in results) >= len(results)


REGRESSION = os.path.join(ROOT, 'test', 'data', 'regression')
REGRESSION_SEED = 2         # the noise seed each of them failed with (their README), or the
SEED_SUFFIX = '_seed'       # one their name ends with after this


def regression_seed(name):
    base = name[:-len('.yaml')]
    head, _, tail = base.rpartition(SEED_SUFFIX)
    return int(tail) if head and tail.isdigit() else REGRESSION_SEED


def test_the_regression_scenes_succeed():
    names = sorted(f for f in os.listdir(REGRESSION)
                   if f.endswith('.yaml') and not f.endswith('.task.yaml'))
    assert names
    results = run_all([(load_scene(os.path.join(REGRESSION, n)), regression_seed(n))
                       for n in names])
    assert share(results) == 1.0, report(results)


ODOM_START = (3.7, -2.2, 2.4)   # a robot that has driven about before (NEATO.md: the pose
                                # does not start at (0, 0))


def _away(job):
    scene, seed = job
    return run_scene(scene, seed=seed, sim_params={'odom_start': ODOM_START})


def test_no_behaviour_assumes_odometry_starts_at_zero():
    # the same scenes with odometry starting elsewhere: every behaviour judged by ground
    # truth still succeeds, and the square closes as well as from zero
    scenes = [generate(b, f, TEST_SEED, 1)[0] for b, f in (
        ('square', 'open'), ('wall', 'rooms'), ('person', 'walk'), ('fsm', 'bumps'))]
    with multiprocessing.get_context('fork').Pool(JOBS) as pool:
        away = pool.map(_away, [(s, TEST_SEED) for s in scenes])
    assert share(away) == 1.0, report(away)
    home = run_all([(scenes[0], TEST_SEED)])[0]
    assert away[0]['figures']['closure_error_m'] == pytest.approx(
        home['figures']['closure_error_m'], abs=0.01)
