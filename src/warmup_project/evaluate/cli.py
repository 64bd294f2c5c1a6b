"""evaluate: run a behaviour on hundreds of generated scenes in lockstep and summarise.

    rosrun warmup_project evaluate BEHAVIOUR [--family F] [--n 200] [--seed S] [--jobs 2]
                                   [--out DIR] [--method M ...] [--scenes DIR]

BEHAVIOUR is square, wall, person, obstacles or fsm; --family one of its families (or
'all', the default). The scenes are drawn from --seed (scene i of family F is the same on
any machine), written to DIR/scenes/ (each opens with `sim.launch world:=`), and run with
the simulator's noise on, seed --seed. --method M adds a row of the behaviour run with
its `method` param set to M (e.g. person's 'baseline', the original 2017 method); repeated, a
row each (obstacles: --method field --method field2017). --scenes DIR
runs the scenes found there (NAME.yaml with NAME.task.yaml) instead of drawing new ones.
Writes DIR/summary.md, DIR/summary.json and DIR/failures/*.png; prints progress to stderr
and the summary to stdout; --results FILE also puts the table into FILE (doc/results.md,
section eval-BEHAVIOUR, or --section eval-BEHAVIOUR-NAME, placed after it: a seed nothing
was tuned on beside the one the failures were fixed on, e.g. --seed 113 --section
eval-person-fresh). Exit status 0 when it ran (whatever the success rate), 2 on bad arguments.
"""
import argparse
import glob
import multiprocessing
import os
import re
import sys
import time

from warmup_project.evaluate import report
from warmup_project.evaluate.episode import methods, run_scene
from warmup_project.evaluate.families import FAMILIES, SEED_STRIDE
from warmup_project.evaluate.scene import TASK_SUFFIX, WORLD_SUFFIX, load_scene

DEFAULT_N = 200
DEFAULT_JOBS = 2
PROGRESS_EVERY_S = 2.0


def _make_scene(job):
    """In a worker: draw scene `index` of a family (or load a file), write it."""
    import random
    behaviour, family, seed, index, scenes_dir, path = job
    if path is not None:
        return load_scene(path)
    scene = FAMILIES[behaviour][family](random.Random(seed * SEED_STRIDE + index), index)
    scene.write(scenes_dir)
    return scene


def _run_job(job):
    scene_job, method, seed = job
    behaviour, family, _, index, _, path = scene_job
    scene = None
    try:
        scene = _make_scene(scene_job)
        return run_scene(scene, method=method, seed=seed)
    except Exception as err:    # a crash is a failure of that scene, reported, not the end
        if scene is not None:
            name, family, world = scene.name, scene.family, scene.world_path
        else:                   # a scene file that cannot be read: named by its path
            name = os.path.basename(path)[:-len(WORLD_SUFFIX)] if path else \
                '%s_%s_%03d' % (behaviour, family, index)
            world = None
        return {'name': name, 'behaviour': behaviour, 'family': family or '?',
                'method': method or 'default', 'seed': seed, 'success': False,
                'why': ['crashed: %r' % err], 'figures': {}, 'extra': {}, 'path': [],
                'person': [], 'sim_s': 0.0, 'wall_s': 0.0, 'world': world}


def parse_args(argv):
    parser = argparse.ArgumentParser(prog='evaluate', description=__doc__.splitlines()[0])
    parser.add_argument('behaviour', choices=sorted(FAMILIES))
    parser.add_argument('--family', default='all')
    parser.add_argument('--n', type=int, default=DEFAULT_N, help='scenes per family')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--jobs', type=int, default=DEFAULT_JOBS)
    parser.add_argument('--out', default=None, help='default: artifacts/eval/BEHAVIOUR')
    parser.add_argument('--method', action='append', default=[],
                        help='also run with this method param (repeat for more rows)')
    parser.add_argument('--scenes', default=None, help='run the scene files in this folder')
    parser.add_argument('--results', default=None,
                        help="also write the summary table into this results document's "
                             "section 'eval-BEHAVIOUR' (doc/results.md)")
    parser.add_argument('--section', default=None,
                        help="with --results: the section to write instead, eval-BEHAVIOUR-NAME "
                             "(NAME of letters, digits, '-' and '_'; e.g. eval-person-fresh for "
                             "a fresh seed), placed after eval-BEHAVIOUR")
    args = parser.parse_args(argv)
    families = FAMILIES[args.behaviour]
    if args.family != 'all' and args.family not in families:
        parser.error('--family %r: %s has %s (or all)' % (args.family, args.behaviour,
                                                          ', '.join(sorted(families))))
    if args.n < 1 or args.jobs < 1 or args.seed < 0:
        parser.error('--n and --jobs must be >= 1, --seed >= 0')
    for method in args.method:
        if method not in methods(args.behaviour):
            parser.error('--method %r: %s has %s' % (method, args.behaviour, ', '.join(
                methods(args.behaviour)) or 'one method only'))
    if len(set(args.method)) < len(args.method):
        parser.error('--method: each method once')
    if args.scenes is not None and not os.path.isdir(args.scenes):
        parser.error('--scenes %s: no such folder' % args.scenes)
    if args.scenes is not None and not glob.glob(os.path.join(args.scenes, '*' + TASK_SUFFIX)):
        parser.error('--scenes %s: no scene in it (a scene is NAME%s beside its world, '
                     'NAME%s, as evaluate writes them into OUT/scenes)'
                     % (args.scenes, TASK_SUFFIX, WORLD_SUFFIX))
    if args.out is None:
        args.out = os.path.join('artifacts', 'eval', args.behaviour)
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        parser.error('--out %s: not a folder' % args.out)
    if args.results is not None and (os.path.isdir(args.results) or not os.path.isdir(
            os.path.dirname(os.path.abspath(args.results)))):
        parser.error('--results %s: want a file in an existing folder' % args.results)
    own = 'eval-' + args.behaviour
    if args.section is not None and (args.results is None or not re.fullmatch(
            re.escape(own) + r'(-[A-Za-z0-9_-]+)?', args.section)):
        # another behaviour's section, or a benchmark's, is not this run's to overwrite
        parser.error("--section %r: want --results too, and %s or %s-NAME (NAME of letters, "
                     "digits, '-' and '_')" % (args.section, own, own))
    return args


def jobs_for(args):
    scenes_dir = os.path.join(args.out, 'scenes')
    scene_jobs = []
    if args.scenes is not None:
        for task in sorted(glob.glob(os.path.join(args.scenes, '*' + TASK_SUFFIX))):
            path = task[:-len(TASK_SUFFIX)] + WORLD_SUFFIX
            scene_jobs.append((args.behaviour, None, args.seed, None, None, path))
    else:
        families = sorted(FAMILIES[args.behaviour]) if args.family == 'all' else [args.family]
        for family in families:
            scene_jobs += [(args.behaviour, family, args.seed, i, scenes_dir, None)
                           for i in range(args.n)]
    return [(sj, m, args.seed) for m in [None] + args.method for sj in scene_jobs]


def evaluate(args, stream=sys.stderr):
    """Run every job; returns the results (a list of run_scene dicts)."""
    jobs = jobs_for(args)
    os.makedirs(args.out, exist_ok=True)
    results, start, last = [], time.monotonic(), 0.0
    with multiprocessing.get_context('fork').Pool(args.jobs) as pool:
        for result in pool.imap_unordered(_run_job, jobs):
            results.append(result)
            now = time.monotonic()
            if now - last >= PROGRESS_EVERY_S or len(results) == len(jobs):
                last = now
                ok = sum(1 for r in results if r['success'])
                stream.write('\revaluate %s: %d/%d scenes, %d succeeded, %.0f s' % (
                    args.behaviour, len(results), len(jobs), ok, now - start))
                stream.flush()
    stream.write('\n')
    return results


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    results = evaluate(args)
    command = 'evaluate ' + ' '.join(sys.argv[1:] if argv is None else argv)
    from warmup_project.world import WorldError, load_world
    for r in results:
        if not r['success'] and r['world']:
            try:
                world = load_world(r['world'])
            except (WorldError, OSError) as err:     # it crashed for this: listed, not drawn
                sys.stderr.write('evaluate: %s not drawn: %s\n' % (r['name'], err))
                continue
            report.draw_failure(args.out, r, world)
    text = report.write_summary(args.out, args.behaviour, results, command)
    sys.stdout.write(text)
    if args.results:
        from warmup_project.tools.results_doc import ResultsDocError, write_section
        table = text.split('\n## Failures')[0].split('\n', 1)[1]
        failures = sum(1 for r in results if not r['success'])
        try:
            own = 'eval-' + args.behaviour
            section = args.section or own
            heading = args.behaviour if section == own else '%s (%s)' % (args.behaviour, section)
            write_section(args.results, section,
                          '## %s\n%s\n%d failures; each is listed with its scene file in `%s`.\n'
                          % (heading, table, failures, os.path.join(args.out, 'summary.md')),
                          after=own)
        except (ResultsDocError, OSError) as err:   # the summary is written: say so, not crash
            sys.stderr.write('evaluate: %s not updated: %s (the summary is in %s)\n'
                             % (args.results, err, args.out))
            return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
