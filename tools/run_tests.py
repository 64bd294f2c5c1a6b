#!/usr/bin/python3
"""Runs every test tier and prints one closing line: `N passed, N failed`.

Tier 1: the unit tests of the pure code (pytest, no ROS master).
Tier 2: every rostest in test/rostest/ against the simulator, one at a time.
Run it through `make test`, which installs, builds and sources the workspace first.
Options: -k PATTERN runs only the rostests whose file name contains PATTERN;
--unit-only / --rostest-only pick a tier; --seeds 2 3 replaces each file's own seeds,
--repeat N runs each rostest N times, and --arg name:=value passes a launch arg to rostest
(for chasing an intermittent failure: `-k wall_follow.test --seeds 2 --repeat 10`).
"""
import argparse
import fcntl
import glob
import re
import shutil
import os
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARTIFACTS = os.path.join(ROOT, 'artifacts')
# Integration tests share 2 cores with everything else: one rostest at a time on this machine.
LOCK_PATH = '/tmp/warmup_project_rostest.lock'
# a test that fails for a known, documented reason writes a line here (rosunit's XML cannot
# say "skipped"); each line moves one case from passed to skipped
KNOWN_FAILURES = os.path.join(ARTIFACTS, 'known_failures.txt')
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


def run_unit():
    """(passed, failed, skipped, names of failed) of the unit tier."""
    xml = os.path.join(ARTIFACTS, 'unit.xml')
    cmd = [sys.executable, '-m', 'pytest', '-q', '-p', 'no:cacheprovider',
           '--junitxml=' + xml, os.path.join(ROOT, 'test', 'unit')]
    print('== unit tests: ' + ' '.join(cmd), flush=True)
    rc = subprocess.call(cmd, cwd=ROOT)
    if not os.path.exists(xml):
        return 0, 1, 0, ['unit tests did not run (pytest exit %d)' % rc]
    return count_junit(xml)


def run_rostests(pattern, seeds=None, repeat=1, launch_args=()):
    results_dir = os.path.join(ARTIFACTS, 'test_results')
    env = dict(os.environ, ROS_TEST_RESULTS_DIR=results_dir,
               ROS_HOME=os.path.join(ARTIFACTS, 'ros_home'))
    os.makedirs(results_dir, exist_ok=True)
    passed = failed = skipped = 0
    names = []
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
                p, f, s, n = run_one(name, seed, label, env, results_dir, launch_args)
                passed, failed, skipped, names = passed + p, failed + f, skipped + s, names + n
    return passed, failed, skipped, names


def run_one(name, seed, label, env, results_dir, launch_args=()):
    print('== rostest %s' % label, flush=True)
    results_dir = tempfile.mkdtemp(prefix='rostest-', dir=results_dir)
    env = dict(env, ROS_TEST_RESULTS_DIR=results_dir)
    out_dir = os.path.join(results_dir, 'warmup_project')
    cmd = ['rostest', 'warmup_project', name]
    if seed is not None:
        cmd.append('seed:=%d' % seed)
    cmd += list(launch_args)
    known_before = len(read_known())
    with open(LOCK_PATH, 'w') as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        start = time.time()
        rc = subprocess.call(cmd, env=env)
        xmls = sorted(glob.glob(os.path.join(out_dir, '*.xml')))
    p = f = 0
    names = []
    known = read_known()[known_before:]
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
    keep = os.path.join(ARTIFACTS, 'rostest_results', label.replace(' ', '_').replace('=', ''))
    os.makedirs(keep, exist_ok=True)
    for xml in xmls:
        shutil.move(xml, os.path.join(keep, os.path.basename(xml)))
    shutil.rmtree(results_dir, ignore_errors=True)
    for line in known:
        print('SKIPPED (%s)' % line)
    print('== %s: %d passed, %d failed%s in %.0f s' % (
        label, p, f, ', %d skipped' % s if s else '', time.time() - start), flush=True)
    return p, f, s, names


def read_known():
    try:
        with open(KNOWN_FAILURES) as f:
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
    parser.add_argument('--arg', action='append', default=[], metavar='NAME:=VALUE',
                        help='a launch arg for every rostest (repeatable)')
    args = parser.parse_args()
    os.makedirs(ARTIFACTS, exist_ok=True)
    if os.path.exists(KNOWN_FAILURES):
        os.remove(KNOWN_FAILURES)
    passed = failed = skipped = 0
    names = []
    if not args.rostest_only:
        p, f, s, n = run_unit()
        passed, failed, skipped, names = passed + p, failed + f, skipped + s, names + n
    if not args.unit_only:
        p, f, s, n = run_rostests(args.k, args.seeds, max(1, args.repeat), args.arg)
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
