#!/usr/bin/python3
"""Runs every test tier and prints one closing line: `N passed, N failed`.

Tier 1: the unit tests of the pure code (pytest, no ROS master).
Tier 2: every rostest in test/rostest/ against the simulator, --jobs at a time (default
2: a rostest's simulator is paced by the wall clock and most use some 40 % of one core, so two
side by side leave the machine half idle; each rostest has its own master on a free port),
never two HEAVY ones at once.
Run it through `make test`, which installs, builds and sources the workspace first.
Options: -k PATTERN runs only the rostests whose file name contains PATTERN;
--unit-only / --rostest-only pick a tier; --seeds 2 3 replaces each file's own seeds,
--repeat N runs each rostest N times, --jobs 1 runs them one at a time, and --arg
name:=value passes a launch arg to rostest (for chasing an intermittent failure:
`-k wall_follow.test --seeds 2 --repeat 10`). Each rostest's output goes to its folder in
artifacts/rostest_results/, and is printed when it fails. With both tiers and --jobs above 1
the unit tier runs beside the rostests, as one heavy job; its output is printed when it ends.
"""
import argparse
import concurrent.futures
import fcntl
import glob
import re
import shutil
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARTIFACTS = os.path.join(ROOT, 'artifacts')
# Integration tests share the machine with everything else: at most --jobs rostests at once,
# over every run of this script (a slot is a lock file, held while a rostest runs).
LOCK_PATH = '/tmp/warmup_project_rostest.lock'
DEFAULT_JOBS = 2
# the longest rostests start first, so that the last to finish is a short one
LONG_FIRST = ('fault_matrix_obstacle_avoid', 'fault_matrix_drive_square', 'sim_start', 'fsm.',
              'fault_matrix', 'person_follow', 'wall_follow')
# ...but never two of these at once: each keeps a core busy (a fault matrix runs its behaviour
# through a dozen faults; sim_start starts a simulator a test), and with two side by side, and a
# third rostest, a robot told to stop by a blind laser was seen still moving (timing, not logic)
HEAVY = ('fault_matrix', 'sim_start')
UNIT = 'unit tests'         # the unit tier, run as one heavy job beside the rostests (pytest
                            # keeps a core busy)
TAIL_LINES = 60             # of a failed rostest's output, printed
RUN_TIMEOUT_S = 900.0       # a rostest still running after this is killed, and failed (each
                            # test node has its own time-limit, far below: this is for a hang)
# a test that fails for a known, documented reason writes a line here (rosunit's XML cannot
# say "skipped"); each line moves one case from passed to skipped. Each rostest writes its own
# file (WARMUP_KNOWN_FAILURES, read by test/rostest/simtest.py), gathered into this one.
KNOWN_FAILURES = os.path.join(ARTIFACTS, 'known_failures.txt')
_report_lock = threading.Lock()    # the known-failures file and what a finished job prints
SEEDS_RE = re.compile(r'<!--\s*seeds:\s*([0-9 ]+)-->')


def seeds_of(test_path):
    """The seeds a .test file asks to be run with (`<!-- seeds: 1 2 3 -->`), or [None]."""
    with open(test_path) as f:
        m = SEEDS_RE.search(f.read())
    return [int(s) for s in m.group(1).split()] if m else [None]


def count_junit(path):
    """(passed, failed, skipped, names of failed) of one JUnit XML file."""
    try:
        tree = ET.parse(path)
    except (ET.ParseError, OSError) as err:
        return 0, 1, 0, ['%s: unreadable results (%s)' % (os.path.basename(path), err)]
    passed, failed, skipped, names = 0, 0, 0, []
    for case in tree.iter('testcase'):
        if case.find('skipped') is not None:
            skipped += 1
            continue
        if case.find('failure') is not None or case.find('error') is not None:
            failed += 1
            names.append('%s.%s' % (case.get('classname'), case.get('name')))
        else:
            passed += 1
    return passed, failed, skipped, names


def run_unit(log_path=None):
    """(passed, failed, skipped, names of failed) of the unit tier. With log_path, pytest's
    output goes there and is printed when it ends (the rostests may be printing meanwhile)."""
    xml = os.path.join(ARTIFACTS, 'unit.xml')
    cmd = [sys.executable, '-m', 'pytest', '-q', '-p', 'no:cacheprovider',
           '--junitxml=' + xml, os.path.join(ROOT, 'test', 'unit')]
    print('== unit tests: ' + ' '.join(cmd), flush=True)
    if os.path.exists(xml):
        os.remove(xml)          # a pytest that dies before writing it must not count the last
    start = time.time()
    if log_path is None:
        rc = subprocess.call(cmd, cwd=ROOT)
    else:
        with open(log_path, 'w') as log:
            rc = subprocess.call(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
        with _report_lock, open(log_path, errors='replace') as log:
            print(log.read(), end='', flush=True)
    if not os.path.exists(xml):
        return 0, 1, 0, ['unit tests did not run (pytest exit %d)' % rc]
    passed, failed, skipped, names = count_junit(xml)
    # pytest's exit status: 0 all passed, 1 some failed; anything else (an internal error,
    # no test collected, interrupted) is a failure of the tier, whatever the XML holds
    if rc not in (0, 1) or (rc == 1 and failed == 0) or (rc == 0 and failed):
        failed += 1
        names.append('unit tests: pytest exit %d' % rc)
    print('== unit tests: %d passed, %d failed in %.0f s' % (passed, failed, time.time() - start),
          flush=True)
    return passed, failed, skipped, names


def run_rostests(pattern, seeds=None, repeat=1, launch_args=(), jobs=DEFAULT_JOBS, unit=False):
    """Every rostest that matches, `jobs` jobs at a time; with unit=True the unit tier too, as
    one of those jobs, a heavy one (its output into artifacts/unit.log)."""
    results_dir = os.path.join(ARTIFACTS, 'test_results')
    env = dict(os.environ, ROS_TEST_RESULTS_DIR=results_dir,
               ROS_HOME=os.path.join(ARTIFACTS, 'ros_home'))
    os.makedirs(results_dir, exist_ok=True)
    runs = []
    tests = sorted(glob.glob(os.path.join(ROOT, 'test', 'rostest', '*.test')))
    for test in tests:
        name = os.path.basename(test)
        if pattern and (pattern != name if pattern.endswith(".test") else pattern not in name):
            continue
        own = seeds_of(test)
        for seed in (seeds if seeds and own != [None] else own):
            for run in range(repeat):
                label = name if seed is None else '%s seed=%d' % (name, seed)
                if repeat > 1:
                    label += ' run=%d' % (run + 1)
                runs.append((name, seed, label))
    # a mistyped -k must not read as a green run of nothing (the unit tier still runs)
    unmatched = bool(pattern) and not runs
    if unmatched:
        print('no rostest matches -k %r (test/rostest/*.test)' % pattern)
    runs.sort(key=lambda r: _rank(r[0]))
    if unit:
        runs.insert(0, (UNIT, None, UNIT))
    if not runs:
        return 0, int(unmatched), 0, ['-k %s: no rostest matches' % pattern] if unmatched else []
    queue = _Queue(runs)
    jobs = max(1, min(jobs, len(runs)))

    def worker():
        out = []
        for run in iter(queue.take, None):
            try:
                if run[0] == UNIT:
                    out.append(run_unit(os.path.join(ARTIFACTS, 'unit.log')))
                else:
                    out.append(run_one(run[0], run[1], run[2], env, results_dir, launch_args,
                                       jobs))
            except Exception as err:        # counted, never lost with the worker's results
                out.append((0, 1, 0, ['%s: the runner failed: %r' % (run[2], err)]))
                print('== %s: the runner failed: %r' % (run[2], err), flush=True)
            finally:
                queue.done(run)
        return out

    passed = failed = skipped = 0
    names = []
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
    try:
        futures = [pool.submit(worker) for _ in range(jobs)]
        for future in futures:
            while True:                 # a short wait, so that Ctrl-C reaches this thread
                try:
                    results = future.result(timeout=1.0)
                    break
                except concurrent.futures.TimeoutError:
                    continue
            for p, f, s, n in results:
                passed, failed, skipped, names = passed + p, failed + f, skipped + s, names + n
    except KeyboardInterrupt:
        queue.stop()                    # nothing more starts; what runs is killed
        _kill_running()
        raise
    finally:
        pool.shutdown(wait=True)
    if unmatched:
        failed, names = failed + 1, names + ['-k %s: no rostest matches' % pattern]
    return passed, failed, skipped, names


def _rank(name):
    """Where a rostest file comes in the order of starting: LONG_FIRST's (by how its name
    begins), then the rest."""
    for k, part in enumerate(LONG_FIRST):
        if name.startswith(part):
            return k
    return len(LONG_FIRST)


def _heavy(name):
    """True for the unit tier and the rostest files whose name begins as one of HEAVY's."""
    return name == UNIT or name.startswith(HEAVY)


class _Queue(object):
    """The rostests still to run, handed out in order, but never two HEAVY ones at once:
    take() -> the next run that may start now (waiting while only a heavy one is left and
    another heavy one runs), or None when there is none left."""

    def __init__(self, runs):
        self.runs = list(runs)
        self.heavy_running = 0
        self.cond = threading.Condition()

    def stop(self):
        """Hand out nothing more (Ctrl-C)."""
        with self.cond:
            self.runs = []
            self.cond.notify_all()

    def take(self):
        with self.cond:
            while True:
                for k, run in enumerate(self.runs):
                    if not (_heavy(run[0]) and self.heavy_running):
                        del self.runs[k]
                        self.heavy_running += 1 if _heavy(run[0]) else 0
                        return run
                if not self.runs:
                    return None
                self.cond.wait()

    def done(self, run):
        with self.cond:
            self.heavy_running -= 1 if _heavy(run[0]) else 0
            self.cond.notify_all()


_running = set()                # the rostest processes running now (Popen)
_running_lock = threading.Lock()


def _kill_running():
    with _running_lock:
        for proc in _running:
            try:
                os.killpg(proc.pid, signal.SIGINT)
            except OSError:
                pass


def _slot(slots):
    """An open, locked slot file: the first free one of `slots`, waiting for one if none is
    (another run of this script may hold them)."""
    while True:
        for k in range(max(1, slots)):
            lock = open('%s.%d' % (LOCK_PATH, k), 'w')
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return lock
            except OSError:
                lock.close()
        time.sleep(1.0)


def run_one(name, seed, label, env, results_dir, launch_args=(), slots=1):
    """Run one rostest, its output into its folder; (passed, failed, skipped, failed names)."""
    results_dir = tempfile.mkdtemp(prefix='rostest-', dir=results_dir)
    known_path = os.path.join(results_dir, 'known_failures.txt')
    env = dict(env, ROS_TEST_RESULTS_DIR=results_dir, WARMUP_KNOWN_FAILURES=known_path)
    out_dir = os.path.join(results_dir, 'warmup_project')
    keep = os.path.join(ARTIFACTS, 'rostest_results', label.replace(' ', '_').replace('=', ''))
    os.makedirs(keep, exist_ok=True)
    log_path = os.path.join(keep, 'rostest.log')
    cmd = ['rostest', 'warmup_project', name]
    if seed is not None:
        cmd.append('seed:=%d' % seed)
    cmd += list(launch_args)
    with _slot(slots):
        print('== rostest %s' % label, flush=True)
        start = time.time()
        with open(log_path, 'w') as log:
            proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT,
                                    start_new_session=True)     # its own group, to kill
            with _running_lock:
                _running.add(proc)
            try:
                rc = proc.wait(timeout=RUN_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                rc = proc.wait()
                log.write('\n%s: killed after %.0f s\n' % (label, RUN_TIMEOUT_S))
            finally:
                with _running_lock:
                    _running.discard(proc)
        xmls = sorted(glob.glob(os.path.join(out_dir, '*.xml')))
    p = f = 0
    names = []
    known = read_known(known_path)
    for xml in xmls:
        if os.path.basename(xml).startswith('rostest-'):
            continue   # rostest's own summary file repeats the test node's cases
        dp, df, _, dn = count_junit(xml)
        p, f = p + dp, f + df
        names += ['%s: %s' % (label, n) for n in dn]
    if rc != 0 and f == 0:
        f = 1
        names.append('%s: rostest exited %d' % (label, rc))
    s = min(len(known), p)
    p -= s
    if p == 0 and f == 0 and s == 0:
        f = 1
        names.append('%s: no test case ran' % label)
    for xml in xmls:
        shutil.move(xml, os.path.join(keep, os.path.basename(xml)))
    shutil.rmtree(results_dir, ignore_errors=True)
    with _report_lock:
        if known:
            with open(KNOWN_FAILURES, 'a') as out:
                out.write(''.join(line + '\n' for line in known))
        if f:
            with open(log_path, errors='replace') as log:
                tail = log.readlines()[-TAIL_LINES:]
            print('-- the last %d lines of %s:\n%s' % (len(tail), log_path, ''.join(tail)))
        for line in known:
            print('SKIPPED (%s)' % line)
        print('== %s: %d passed, %d failed%s in %.0f s' % (
            label, p, f, ', %d skipped' % s if s else '', time.time() - start), flush=True)
    return p, f, s, names


def read_known(path=KNOWN_FAILURES):
    try:
        with open(path) as f:
            return [line.strip() for line in f if line.strip()]
    except OSError:
        return []


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('-k', default='', help='only rostests whose file name contains this')
    parser.add_argument('--unit-only', action='store_true')
    parser.add_argument('--rostest-only', action='store_true')
    parser.add_argument('--seeds', type=int, nargs='+', help="instead of each file's seeds")
    parser.add_argument('--repeat', type=int, default=1, help='run each rostest this often')
    parser.add_argument('--jobs', type=int, default=DEFAULT_JOBS,
                        help='jobs at once (default %d): rostests, and the unit tier as one '
                             'of them when both tiers run' % DEFAULT_JOBS)
    parser.add_argument('--arg', action='append', default=[], metavar='NAME:=VALUE',
                        help='a launch arg for every rostest (repeatable)')
    args = parser.parse_args()
    os.makedirs(ARTIFACTS, exist_ok=True)
    if os.path.exists(KNOWN_FAILURES):
        os.remove(KNOWN_FAILURES)
    passed = failed = skipped = 0
    names = []
    both = not args.rostest_only and not args.unit_only
    if not args.rostest_only and (args.unit_only or args.jobs <= 1):
        p, f, s, n = run_unit()
        passed, failed, skipped, names = passed + p, failed + f, skipped + s, names + n
    if not args.unit_only:
        p, f, s, n = run_rostests(args.k, args.seeds, max(1, args.repeat), args.arg, args.jobs,
                                  unit=both and args.jobs > 1)
        passed, failed, skipped, names = passed + p, failed + f, skipped + s, names + n
    for n in names:
        print('FAILED: ' + n)
    for line in read_known():
        print('KNOWN FAILURE (skipped): ' + line)
    print('%d skipped (neither passed nor failed)' % skipped)
    print('%d passed, %d failed' % (passed, failed))     # the closing line CI reads
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
