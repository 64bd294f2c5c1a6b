#!/usr/bin/python3
"""The project's benchmark: prints figures, asserts nothing (tests assert; this measures).

    make bench                         (or: source ws/devel/setup.bash; tools/bench.py)
    tools/bench.py --only perception   one part: perception, latency, behaviours, speed

0. sim: the simulator alone (tools/bench_sim.py): real-time factor, cost of a scan, memory.
1. perception: compute time of each perception step per scan, and of each behaviour's whole
   control step, on every scan of the real recordings (pure code, no ROS): median and 99th
   percentile, ms.
2. latency: scan-to-cmd_vel latency of each controller in the simulator at speed 1: from a
   scan's arrival to the next command (wall ms), median and 99th percentile.
3. behaviours: the acceptance figures of ours and of the original's baselines, side by side,
   from the scorer (ground truth), seeds 1 to 5.
4. speed: the simulator with one controller and the scorer at speed 1, 10, 20 and as fast as
   it goes: the real-time factor achieved and the square's figures at each (they should not
   change with the speed).
5. lockstep: the evaluator's lockstep runner (no ROS): one episode of each behaviour's first
   family on one core (real-time factor, the fastest of EPISODE_REPEATS runs), and a family's
   scenes with 2 jobs (s per 200).
6. control: the compute time of each controller's control step (step(): what the control
   loop does before each command) and of its scan callback (on_scan(): with obstacles'
   planner the grid, the scan match and the plan, on the subscriber thread) in lockstep, on
   CONTROL_SCENES evaluator scenes of each family (seed 1), one core: median and 99th
   percentile, ms; obstacles for each of its methods.
--results FILE writes each part into FILE's 'bench-PART' section (doc/results.md).
Each simulated run is a roslaunch on a private port plus a small client process; the
figures come back as JSON on the client's stdout.
"""
import argparse
import glob
import json
import os
import random
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src'))
BAGS = os.environ.get('WARMUP_BAGS') or os.path.join(ROOT, '..', 'shared', 'bags')
SEEDS = (1, 2, 3, 4, 5)
LOCKSTEP_SCENES = 20
EPISODE_REPEATS = 3      # a lockstep episode is timed this often and the fastest counts: the
                         # least disturbed by the machine (a VM's single runs vary by a third)
CONTROL_SCENES = 3
START_WALL_S = 60.0


def percentile(values, q):
    import numpy as np
    return float(np.percentile(values, q)) if len(values) else float('nan')


# --- 1. perception on the recordings ---------------------------------------------------

def controller_steps():
    """Each behaviour's per-scan work as pure code (the wall follower's corners method and
    the obstacle avoider's field method, with their default params): name -> a function
    (scan, t, pose) -> command. The same calls as those controllers' step()."""
    import math
    import numpy as np
    from warmup_project import neato
    from warmup_project.control.field_law import FieldLaw
    from warmup_project.control.clearance import rear_clearance
    from warmup_project.control.person_law import PersonLaw
    from warmup_project.control.wall_law import WallFollowMachine
    from warmup_project.control import field_navigator
    from warmup_project.perception import field, wall
    from warmup_project.perception.person import PersonTracker
    from warmup_project.perception.scan_memory import ScanMemory
    finder, machine = wall.WallFinder(), WallFollowMachine(-1)
    half = neato.ROBOT_RADIUS_M + 0.05
    tracker, person_law = PersonTracker(), PersonLaw()
    memory, law = ScanMemory(), FieldLaw()
    wall_memory = ScanMemory(window_s=wall.DEFAULT_MEMORY_S)
    navigator = field_navigator.FieldNavigator(field.PotentialField(),
                                               field_navigator.ProgressMonitor())
    goal = np.array((3.0, 0.0))

    def wall_step(scan, t, pose):
        wall_memory.add(t, pose, scan.xy)
        view = wall.look(finder, wall_memory.points(t, pose), wall.RIGHT, half)
        return machine.step(pose, view.side_wall, view.ahead_m, view.across)

    def person_step(scan, t, pose):
        est = tracker.update(scan.xy, t, pose)
        if est is None:
            return 0.0, 0.0
        return person_law.compute(est.range_m, est.bearing_rad, est.vx_mps,
                                  rear_clearance(scan.xy, neato.ROBOT_RADIUS_M))

    def obstacle_step(scan, t, pose):
        memory.add(t, pose, scan.xy)
        points = memory.points(t, pose)
        state = navigator.update(t, points, goal)
        return law.compute(state.forces.total, field.clearance_ahead(points, state.forces.total),
                           math.hypot(*goal))
    return {'wall follower step, corners method (memory + 3 fits + corner machine)': wall_step,
            'person follower step (tracker + law)': person_step,
            'obstacle avoider step, field method (memory + field + navigator + law)':
                obstacle_step}


def bench_perception():
    import rosbag
    from warmup_project import neato
    from warmup_project.geometry import Pose2D
    from warmup_project.perception.field import PotentialField
    from warmup_project.perception.person import CentroidBaseline, PersonTracker
    from warmup_project.perception.wall import WallFinder
    finder, field = WallFinder(), PotentialField()
    names = ['wall fit (WallFinder)', 'person tracker (PersonTracker)',
             'person baseline (CentroidBaseline)', 'obstacle field (PotentialField)']
    times = {}
    scans = 0
    still = Pose2D(0.0, 0.0, 0.0)
    for path in sorted(glob.glob(os.path.join(BAGS, '*.bag'))):
        tracker, baseline = PersonTracker(), CentroidBaseline()
        steps = controller_steps()       # fresh state per recording
        with rosbag.Bag(path) as bag:
            for _, msg, stamp in bag.read_messages(topics=['/scan']):
                scan = neato.scan_from_msg(msg)
                t = stamp.to_sec()
                scans += 1
                calls = [(names[0], lambda: finder.compute(scan.xy)),
                         (names[1], lambda: tracker.update(scan.xy, t)),
                         (names[2], lambda: baseline.update(scan.xy, t)),
                         (names[3], lambda: field.compute(scan.xy, (3.0, 0.0)))]
                calls += [(name, (lambda f=f: f(scan, t, still))) for name, f in steps.items()]
                for name, call in calls:
                    t0 = time.perf_counter()
                    call()
                    times.setdefault(name, []).append(1000.0 * (time.perf_counter() - t0))
    lines = ['| per scan | median ms | p99 ms |', '|---|---|---|']
    for name, ms in times.items():
        lines.append('| %s | %.2f | %.2f |' % (name, percentile(ms, 50), percentile(ms, 99)))
    return ('On %d scans of the recordings, this machine, one core; the last three rows are a '
            "whole control step (the robot's pose held still): the wall follower's corners "
            "method, the person follower, the obstacle avoider's field method (the default "
            "methods, contour and planner, need the robot to move: their steps are timed in "
            "lockstep, in the control section):\n\n" % scans + '\n'.join(lines))


# --- simulated runs ------------------------------------------------------------------------

def free_port():
    import socket
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    return port


def run_sim(launch, args, client_args, timeout_wall_s):
    """roslaunch LAUNCH ARGS on a private master, run the client, return its JSON."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port,
               ROS_HOME=os.path.join(ROOT, 'artifacts', 'bench_ros_home'))
    cmd = ['roslaunch', '-p', str(port), 'warmup_project', launch] + \
          ['%s:=%s' % kv for kv in args.items()]
    launcher = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        out = subprocess.run([sys.executable, os.path.abspath(__file__), '--client'] +
                             client_args, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, universal_newlines=True,
                             timeout=timeout_wall_s + START_WALL_S)
        if out.returncode != 0:
            return {'error': out.stderr.strip().splitlines()[-1:] or ['client failed']}
        return json.loads(out.stdout.strip().splitlines()[-1])
    except subprocess.TimeoutExpired:
        return {'error': 'timed out'}
    finally:
        os.killpg(launcher.pid, signal.SIGINT)
        try:
            launcher.wait(20)
        except subprocess.TimeoutExpired:
            os.killpg(launcher.pid, signal.SIGKILL)


def client(argv):
    """Runs inside the launched system: waits, measures, prints one JSON line."""
    p = argparse.ArgumentParser()
    p.add_argument('--client', action='store_true')
    p.add_argument('--sim-s', type=float, required=True)
    p.add_argument('--until-node-exits', default='')
    p.add_argument('--latency', action='store_true')
    a = p.parse_args(argv)
    import rosgraph
    import rospy
    from geometry_msgs.msg import Twist
    from sensor_msgs.msg import LaserScan
    from std_srvs.srv import Trigger
    master = rosgraph.Master('/bench_client')
    deadline = time.time() + START_WALL_S
    while True:     # rospy reads /use_sim_time once, at init_node: wait for the launch to set it
        try:
            if master.getParam('/use_sim_time'):
                break
        except Exception:   # the master is not up yet, or the param is not set yet
            pass
        if time.time() > deadline:
            raise SystemExit('no /use_sim_time on the master')
        time.sleep(0.1)
    rospy.init_node('bench_client', anonymous=True, disable_signals=True)
    rospy.wait_for_service('score/report', timeout=START_WALL_S)
    deadline = time.time() + START_WALL_S
    while rospy.get_time() == 0.0 and time.time() < deadline:
        time.sleep(0.01)
    scans, lat = [], []

    def on_scan(_):
        scans.append(time.time())

    def on_cmd(_):
        now = time.time()
        while scans:
            lat.append(1000.0 * (now - scans.pop(0)))
    if a.latency:
        rospy.Subscriber('scan', LaserScan, on_scan, queue_size=10)
        rospy.Subscriber('cmd_vel', Twist, on_cmd, queue_size=10)
    def node_alive(name):
        try:
            master.lookupNode('/' + name)
            return True
        except rosgraph.MasterError:
            return False
    wall0, sim0 = time.time(), rospy.get_time()
    seen = False        # the node may register after this client starts: wait for it first
    while rospy.get_time() - sim0 < a.sim_s:
        if a.until_node_exits:
            alive = node_alive(a.until_node_exits)
            if seen and not alive:
                break
            seen = seen or alive
            if not seen and time.time() - wall0 > START_WALL_S:
                raise SystemExit('%s never started' % a.until_node_exits)
        time.sleep(0.05)
    wall, sim = time.time() - wall0, rospy.get_time() - sim0
    figures = json.loads(rospy.ServiceProxy('score/report', Trigger)().message)
    out = {'rtf': sim / wall if wall > 0 else None, 'sim_s': sim, 'figures': figures}
    if a.latency:
        out['latency_ms'] = [percentile(lat, 50), percentile(lat, 99)]
    print(json.dumps(out))


# --- 2., 3., 4. ------------------------------------------------------------------------

BEHAVIOURS = [
    # (label, launch, args, sim seconds, node that ends when done or '', figure keys)
    ('square, ours', 'drive_square.launch', {}, 40.0, 'drive_square',
     ('closure_error_m', 'corners_deg', 'sides_m', 'square_time_s', 'bumps')),
    ('wall, ours', 'wall_follow.launch', {}, 90.0, '',
     ('wall_distance_m', 'wall_within_band_fraction', 'wall_heading_error_deg', 'corners',
      'bumps')),
    ('person, ours', 'person_follow.launch', {'method': 'tracker'}, 60.0, '',
     ('person_distance_m', 'person_within_band_fraction', 'person_losses', 'bumps')),
    ('person, original baseline', 'person_follow.launch', {'method': 'baseline'}, 60.0, '',
     ('person_distance_m', 'person_within_band_fraction', 'person_losses', 'bumps')),
    ('obstacles, ours', 'obstacle_avoid.launch', {'method': 'planner'}, 60.0,
     'obstacle_avoid', ('goal_reached', 'time_to_goal_s', 'final_goal_distance_m', 'bumps')),
    ('obstacles, field', 'obstacle_avoid.launch', {'method': 'field'}, 60.0,
     'obstacle_avoid', ('goal_reached', 'time_to_goal_s', 'final_goal_distance_m', 'bumps')),
    ('obstacles, original baseline', 'obstacle_avoid.launch', {'method': 'field2017'}, 60.0,
     'obstacle_avoid', ('goal_reached', 'time_to_goal_s', 'final_goal_distance_m', 'bumps')),
]


def fmt(v):
    if isinstance(v, float):
        return '%.3g' % v
    if isinstance(v, list):
        return '[' + ', '.join(fmt(x) for x in v) + ']'
    return str(v)


def bench_latency():
    lines = ['| controller | scan to cmd_vel, median ms | p99 ms |', '|---|---|---|']
    for label, launch, args, sim_s, node, _ in BEHAVIOURS:
        if 'baseline' in label or 'square' in label or label == 'obstacles, field':
            continue        # the square runs on odometry alone
        r = run_sim(launch, dict(args, sim='true', score='true', speed=1, seed=1),
                    ['--sim-s', '20', '--latency'], 40)
        med, p99 = r.get('latency_ms', [float('nan')] * 2)
        lines.append('| %s | %.0f | %.0f |' % (label.split(',')[0], med, p99))
    return '\n'.join(lines)


def bench_behaviours(speed):
    lines = ['| run | seeds | figures (median over seeds where numeric; per seed otherwise) |',
             '|---|---|---|']
    for label, launch, args, sim_s, node, keys in BEHAVIOURS:
        per_seed = []
        for seed in SEEDS:
            r = run_sim(launch, dict(args, sim='true', score='true', speed=speed, seed=seed),
                        ['--sim-s', str(sim_s), '--until-node-exits', node], sim_s / speed + 30)
            per_seed.append(r.get('figures', {}))
        cells = []
        for k in keys:
            vals = [f.get(k) for f in per_seed]
            nums = [v for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)]
            if len(nums) == len(vals) and nums:
                cells.append('%s %s (%s..%s)' % (k, fmt(percentile(nums, 50)), fmt(min(nums)),
                                                fmt(max(nums))))
            else:
                cells.append('%s %s' % (k, ' / '.join(fmt(v) for v in vals)))
        lines.append('| %s | %d | %s |' % (label, len(SEEDS), '; '.join(cells)))
    return '\n'.join(lines)


def bench_speed():
    lines = ['| ~speed asked | ~tick_s, ~clock_every | real-time factor achieved (wall '
             'follower + scorer + sim) | wall distance m, in band | square closure m | '
             'square corners deg |', '|---|---|---|---|---|---|']
    for speed, tick, every in ((1, 0.01, 1), (10, 0.01, 1), (20, 0.01, 1), (0, 0.01, 1),
                               (20, 0.01, 5), (0, 0.01, 5), (0, 0.025, 2)):
        common = dict(sim='true', score='true', speed=speed, seed=1, tick_s=tick,
                      clock_every=every)
        wall = run_sim('wall_follow.launch', common, ['--sim-s', '60'], 90)
        square = run_sim('drive_square.launch', common,
                         ['--sim-s', '40', '--until-node-exits', 'drive_square'], 60)
        wf, sf = wall.get('figures', {}), square.get('figures', {})
        lines.append('| %s | %s, %d | %s | %s, %s | %s | %s |' % (
            speed or 'as fast as possible', tick, every, fmt(wall.get('rtf')),
            fmt(wf.get('wall_distance_m')), fmt(wf.get('wall_within_band_fraction')),
            fmt(sf.get('closure_error_m')), fmt(sf.get('corners_deg'))))
    return ('Seed 1, one controller and the scorer with the simulator; the figures should not '
            'change with the speed. Every node that uses sim time takes each /clock message '
            '(about 3,500 a second in all on this machine), so fewer /clock messages (a '
            'longer step, or a /clock every few steps) go faster:\n\n'
            + '\n'.join(lines))


def bench_sim():
    out = subprocess.run([sys.executable, os.path.join(ROOT, 'tools', 'bench_sim.py')],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True)
    return out.stdout.strip()


def bench_lockstep():
    from warmup_project.evaluate.episode import run_scene
    from warmup_project.evaluate.families import FAMILIES, generate
    lines = ['| behaviour, family | episode sim s | real-time factor, one core (best of %d) | '
             '%d scenes with 2 jobs, wall s | projected for 200, s |'
             % (EPISODE_REPEATS, LOCKSTEP_SCENES),
             '|---|---|---|---|---|']
    for behaviour in ('square', 'wall', 'person', 'obstacles', 'fsm'):
        family = sorted(FAMILIES[behaviour])[0]
        scene = generate(behaviour, family, 1, 1)[0]
        r = min((run_scene(scene, seed=1) for _ in range(EPISODE_REPEATS)),
                key=lambda run: run['wall_s'])
        t0 = time.time()
        out = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'evaluate'),
                              behaviour, '--family', family, '--n', str(LOCKSTEP_SCENES),
                              '--jobs', '2', '--out', os.path.join(ROOT, 'artifacts',
                                                                   'bench_eval', behaviour)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, 'src')))
        wall_s = time.time() - t0
        lines.append('| %s, %s | %.0f | %.0f | %.0f%s | %.0f |' % (
            behaviour, family, r['sim_s'], r['sim_s'] / r['wall_s'], wall_s,
            '' if out.returncode == 0 else ' (failed)', wall_s * 200.0 / LOCKSTEP_SCENES))
    return '\n'.join(lines)


def bench_control():
    from warmup_project.evaluate.episode import CONTROLLERS, methods, run_scene
    from warmup_project.evaluate.families import FAMILIES, generate
    lines = ['| behaviour | method | steps | step median ms | step p99 ms | scans | '
             'on_scan median ms | on_scan p99 ms |', '|---|---|---|---|---|---|---|---|']
    for behaviour, cls in sorted(CONTROLLERS.items()):
        scenes = [s for family in sorted(FAMILIES[behaviour])
                  for s in generate(behaviour, family, 1, CONTROL_SCENES)]
        default = next((p.default for p in getattr(cls, 'PARAMS', ()) if p.name == 'method'),
                       None)
        for method in methods(behaviour) or (None,):
            times = {'step': [], 'on_scan': []}
            own = {name: name in cls.__dict__ for name in times}
            originals = {name: getattr(cls, name) for name in times}
            for name, fn in originals.items():
                setattr(cls, name, _timed(fn, times[name]))
            try:
                for scene in scenes:
                    run_scene(scene, method=method, seed=1)
            finally:
                for name, fn in originals.items():
                    if own[name]:
                        setattr(cls, name, fn)
                    else:
                        delattr(cls, name)      # back to the base class's
            label = 'default' if method is None else method + (
                ' (default)' if method == default else '')
            step, scan = times['step'], times['on_scan']
            lines.append('| %s | %s | %d | %.2f | %.2f | %d | %.2f | %.2f |' % (
                behaviour, label, len(step), percentile(step, 50), percentile(step, 99),
                len(scan), percentile(scan, 50), percentile(scan, 99)))
    return ("Each controller's step() (the control loop's work before each command) and "
            "on_scan() (the scan callback's, on rospy's subscriber thread: with obstacles' "
            "planner the grid, the scan match and the plan) in lockstep, %d scenes of each "
            "family (seed 1), one core:\n\n" % CONTROL_SCENES + '\n'.join(lines))


def _timed(fn, ms):
    """fn (a method), its every call's milliseconds appended to ms."""
    def timed(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            ms.append(1000.0 * (time.perf_counter() - t0))
    return timed


def main():
    if '--client' in sys.argv:
        return client(sys.argv[1:])
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('--only', choices=('sim', 'perception', 'latency', 'behaviours', 'speed',
                                      'lockstep', 'control'))
    p.add_argument('--results', help="write each part into this file's 'bench-PART' section")
    p.add_argument('--speed', type=float, default=10.0, help='speed factor of the behaviour runs')
    a = p.parse_args()
    random.seed(0)
    parts = [('sim', bench_sim), ('perception', bench_perception), ('latency', bench_latency),
             ('behaviours', lambda: bench_behaviours(a.speed)), ('speed', bench_speed),
             ('lockstep', bench_lockstep), ('control', bench_control)]
    print('# warmup_project benchmark (%s, %d cores)\n' % (os.uname().nodename, os.cpu_count()))
    status = 0
    for name, fn in parts:
        if a.only and a.only != name:
            continue
        t0 = time.time()
        part = '### %s\n\n%s\n\n(%.0f s)\n' % (name, fn(), time.time() - t0)
        print(part, flush=True)
        if a.results:               # each part into its own section, as soon as it is measured
            from warmup_project.tools.results_doc import ResultsDocError, write_section
            try:
                write_section(a.results, 'bench-' + name,
                              '## Benchmark (%s)\n\n%s' % (name, part))
            except (ResultsDocError, OSError) as err:   # the figures are printed above
                sys.stderr.write('bench: %s not updated: %s\n' % (a.results, err))
                status = 2
    return status


if __name__ == '__main__':
    sys.exit(main())
