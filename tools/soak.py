#!/usr/bin/python3
"""Soak: the state machine demo for a long stretch of sim time, with noise and random bumps.

    source ws/devel/setup.bash && /usr/bin/python3 tools/soak.py [--sim-minutes 30] [--speed 20]

Starts its own master and fsm.launch (headless, the simulator at --speed, noise on, cmd_guard)
in a copy of the fsm world whose person walks a loop through the robot's start, so that after
a sim/reset the person may walk into the robot. While sim time runs it taps the bumper
(sim/press_bump) at random (exponential intervals, mean --bump-every-s of sim time) and now and
then calls sim/reset (mean --reset-every-s). At the end it prints: the state machine's
transitions and squares done, true contacts and the fastest ground-truth speed at one, each
node's RSS (from /proc) at start, after the warm-up and at the end; and it checks that no node
died and that no node's RSS grew by more than --max-growth-mb after the warm-up. Exit status
0 when both hold. A benchmark, not a test tier.
"""
import argparse
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WARMUP_SIM_S = 120.0           # RSS after this much sim time is the baseline for growth
POLL_WALL_S = 0.2
START_WALL_S = 60.0
RSS_SAMPLE_SIM_S = 60.0
SOAK_WORLD = """# the fsm world, with the person's loop passing through the robot's start (soak only)
robot: {x: -1.5, y: -1.5, yaw: 0.0}
walls:
  - [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]
person:
  path: [[-0.3, -1.5], [1.5, -1.5, 8.0], [1.5, 1.5, 8.0], [-1.5, 1.5, 8.0], [-1.5, -2.2, 4.0]]
  speed: 0.2
  loop: true
"""


def rss_kb(pid):
    try:
        with open('/proc/%d/status' % pid) as f:
            for line in f:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def node_pids():
    """{node name: pid} of every node registered with the master (this one and rosout aside)."""
    import rosgraph
    master = rosgraph.Master('/soak')
    pubs, subs, srvs = master.getSystemState()
    names = set(n for _, nodes in pubs + subs + srvs for n in nodes)
    out = {}
    for name in sorted(names):
        if name.startswith('/soak') or name == '/rosout':
            continue
        try:
            code, _, pid = xmlrpc.client.ServerProxy(master.lookupNode(name)).getPid('/soak')
            if code == 1:
                out[name] = pid
        except Exception:   # a node that went away between the two calls
            pass
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--sim-minutes', type=float, default=30.0)
    ap.add_argument('--speed', type=float, default=20.0)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--port', type=int, default=11471)
    ap.add_argument('--bump-every-s', type=float, default=45.0, help='mean sim s between taps')
    ap.add_argument('--reset-every-s', type=float, default=240.0,
                    help='mean sim s between sim/reset calls')
    ap.add_argument('--max-growth-mb', type=float, default=30.0,
                    help='largest RSS growth of any node after the warm-up, MB')
    args = ap.parse_args()

    os.environ['ROS_MASTER_URI'] = 'http://localhost:%d' % args.port
    os.environ.setdefault('ROS_HOME', os.path.join(ROOT, 'artifacts', 'ros_home'))
    os.makedirs(os.environ['ROS_HOME'], exist_ok=True)
    world = tempfile.NamedTemporaryFile('w', prefix='soak_world_', suffix='.yaml', delete=False)
    world.write(SOAK_WORLD)
    world.close()
    log_path = os.path.join(os.environ['ROS_HOME'], 'soak_launch.log')
    log = open(log_path, 'w')
    launch = [
        'roslaunch', '-p', str(args.port), os.path.join(ROOT, 'launch', 'fsm.launch'),
        'headless:=true', 'speed:=%g' % args.speed, 'seed:=%d' % args.seed, 'noise:=true',
        'world:=' + world.name, 'status_period_s:=0']
    proc = subprocess.Popen(launch, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        return soak(args, proc, log_path)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
        os.unlink(world.name)


def soak(args, proc, log_path):
    import rospy
    from nav_msgs.msg import Odometry
    from std_msgs.msg import Int8MultiArray, String
    from std_srvs.srv import Empty, Trigger

    deadline = time.time() + START_WALL_S
    while True:
        try:
            import rosgraph
            if rosgraph.Master('/soak').is_online():
                break
        except Exception:
            pass
        if time.time() > deadline or proc.poll() is not None:
            print('soak: the launch did not come up; see %s' % log_path)
            return 2
        time.sleep(0.5)
    rospy.init_node('soak', disable_signals=True)
    rospy.wait_for_service('sim/press_bump', timeout=START_WALL_S)
    press = rospy.ServiceProxy('sim/press_bump', Trigger)
    reset = rospy.ServiceProxy('sim/reset', Empty)

    stats = {'transitions': [], 'contacts': 0, 'max_contact_mps': 0.0, 'speed': 0.0,
             'was_contact': False, 'taps': 0, 'resets': 0}

    def on_state(msg):
        stats['transitions'].append((rospy.get_time(), msg.data))

    def on_truth(msg):
        stats['speed'] = abs(msg.twist.twist.linear.x)

    def on_contact(msg):
        now = any(msg.data)
        if now and not stats['was_contact']:
            stats['contacts'] += 1
            stats['max_contact_mps'] = max(stats['max_contact_mps'], stats['speed'])
        stats['was_contact'] = now

    rospy.Subscriber('fsm/state', String, on_state)
    rospy.Subscriber('sim/ground_truth', Odometry, on_truth)
    rospy.Subscriber('sim/contact', Int8MultiArray, on_contact)

    while rospy.get_time() <= 0.0:
        time.sleep(POLL_WALL_S)
    rng = random.Random(args.seed)
    end_sim_s = args.sim_minutes * 60.0
    next_tap = rng.expovariate(1.0 / args.bump_every_s)
    next_reset = rng.expovariate(1.0 / args.reset_every_s)
    time.sleep(2.0)
    pids = node_pids()
    rss = {name: [(rospy.get_time(), rss_kb(pid))] for name, pid in pids.items()}
    warm = {}
    next_sample = RSS_SAMPLE_SIM_S
    wall0 = time.time()
    print('soak: nodes %s; %.0f min of sim time at speed %g' % (
        ', '.join('%s (pid %d)' % kv for kv in sorted(pids.items())), args.sim_minutes,
        args.speed), flush=True)
    while True:
        t = rospy.get_time()
        if t >= end_sim_s:
            break
        if proc.poll() is not None:
            print('soak: roslaunch ended early (status %r); see %s' % (proc.returncode, log_path))
            break
        if t >= next_tap:
            try:
                press()
                stats['taps'] += 1
            except Exception as err:
                print('soak: press_bump failed: %s' % err)
            next_tap = t + rng.expovariate(1.0 / args.bump_every_s)
        if t >= next_reset:
            try:
                reset()
                stats['resets'] += 1
            except Exception as err:
                print('soak: sim/reset failed: %s' % err)
            next_reset = t + rng.expovariate(1.0 / args.reset_every_s)
        if t >= next_sample:
            for name, pid in pids.items():
                rss[name].append((t, rss_kb(pid)))
            if not warm and t >= WARMUP_SIM_S:
                warm = {name: rss[name][-1][1] for name in pids}
            next_sample += RSS_SAMPLE_SIM_S
            state = stats['transitions'][-1][1] if stats['transitions'] else '?'
            print('soak: sim %.0f s (wall %.0f s, x%.1f): state %s, %d state messages, %d taps, '
                  '%d contacts' % (t, time.time() - wall0, t / max(1e-3, time.time() - wall0),
                                   state, len(stats['transitions']), stats['taps'],
                                   stats['contacts']), flush=True)
        time.sleep(POLL_WALL_S)
    sim_s, wall_s = rospy.get_time(), time.time() - wall0
    end = {name: rss_kb(pid) for name, pid in pids.items()}
    dead = sorted(name for name, kb in end.items() if kb is None)
    states = [s for _, s in stats['transitions']]
    squares = sum(1 for a, b in zip(states, states[1:])
                  if a == 'DRIVE_SQUARE' and b == 'PERSON_FOLLOW')
    print('')
    print('soak: %.0f s of sim time in %.0f s of wall time (x%.1f), seed %d' % (
        sim_s, wall_s, sim_s / max(wall_s, 1e-3), args.seed))
    print('soak: %d state messages (%d transitions), %d squares done, %d taps on the bumper, '
          '%d sim/reset, %d true contacts (fastest %.3f m/s)' % (
              len(states), max(0, len(states) - 1), squares, stats['taps'], stats['resets'],
              stats['contacts'], stats['max_contact_mps']))
    times = [t for t, _ in stats['transitions']] + [sim_s]
    square_s = [b - a for (a, s_), b in zip(stats['transitions'], times[1:])
                if s_ == 'DRIVE_SQUARE']
    if square_s:
        print('soak: time in DRIVE_SQUARE per square, sim s: median %.0f, longest %.0f '
              '(a square ends only once its four sides are driven)'
              % (sorted(square_s)[len(square_s) // 2], max(square_s)))
    print('soak: RSS per node, MB (start / after %.0f s warm-up / end / growth after warm-up):'
          % WARMUP_SIM_S)
    worst = 0.0
    for name in sorted(pids):
        start_kb = rss[name][0][1]
        warm_kb = warm.get(name, start_kb)
        end_kb = end[name]
        growth = (end_kb - warm_kb) / 1024.0 if end_kb and warm_kb else float('nan')
        worst = max(worst, growth if growth == growth else 0.0)
        print('  %-14s %7.1f %7.1f %7s %+7.1f' % (
            name, (start_kb or 0) / 1024.0, (warm_kb or 0) / 1024.0,
            '%.1f' % (end_kb / 1024.0) if end_kb else 'DEAD', growth))
    ok = not dead and worst <= args.max_growth_mb and sim_s >= end_sim_s
    print('soak: %s: %s; largest growth %.1f MB (bound %.0f MB)' % (
        'PASS' if ok else 'FAIL', 'no node died' if not dead else 'dead: ' + ', '.join(dead),
        worst, args.max_growth_mb))
    rospy.signal_shutdown('soak done')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
