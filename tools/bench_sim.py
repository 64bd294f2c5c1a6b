#!/usr/bin/python3
"""Benchmark of neato_sim: achieved real-time factor, cost of one scan, peak memory.

For each world (room, obstacles) and each speed (1, 10, as fast as possible, and as fast as
possible with ~clock_every 5: one /clock per odometry message instead of one per tick) it
starts a private ROS master and a neato_sim, lets the robot drive in circles,
and measures over RUN_WALL_S of wall time:
  - the achieved real-time factor: sim time advanced / wall time elapsed (from /clock);
  - peak memory of the simulator process (VmHWM, MB);
and, in this process, the cost of one scan (ray cast, noise, dropouts) in ms.
Run it with the workspace sourced:  /usr/bin/python3 tools/bench_sim.py
"""
import argparse
import os
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src'))

import numpy as np  # noqa: E402

from warmup_project.geometry import Pose2D  # noqa: E402
from warmup_project.sim.laser import Laser  # noqa: E402
from warmup_project.world import load_world  # noqa: E402

WORLDS = ('room', 'obstacles')
# (~speed, ~clock_every): speed 0 = as fast as possible
RUNS = ((1.0, 1), (10.0, 1), (0.0, 1), (0.0, 5))
RUN_WALL_S = 6.0
SETTLE_WALL_S = 1.0
SCANS_TIMED = 500
MASTER_WAIT_S = 10.0
STOP_WAIT_S = 5.0
CIRCLE_CMD = ('0.2', '0.6')      # linear m/s, angular rad/s


def scan_cost_ms(world_name):
    world = load_world(world_name)
    laser = Laser(np.random.default_rng(0))
    start = world.robot_start
    laser.scan(world, start)
    t0 = time.perf_counter()
    for i in range(SCANS_TIMED):
        laser.scan(world, Pose2D(start.x, start.y, start.yaw + 0.01 * i))
    return (time.perf_counter() - t0) / SCANS_TIMED * 1000.0


def free_port():
    with socket.socket() as s:
        s.bind(('localhost', 0))
        return s.getsockname()[1]


def peak_memory_mb(pid):
    try:
        with open('/proc/%d/status' % pid) as f:
            for line in f:
                if line.startswith('VmHWM:'):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float('nan')


def stop(proc):
    """Terminate a child process, killing it if it does not end within STOP_WAIT_S."""
    proc.terminate()
    try:
        proc.wait(timeout=STOP_WAIT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def run_sim(world, speed, clock_every, env):
    """(achieved factor, peak MB) of one neato_sim run."""
    import rospy
    from geometry_msgs.msg import Twist
    from rosgraph_msgs.msg import Clock
    sim = subprocess.Popen([sys.executable, '-c', 'from warmup_project.sim.node import main; main()',
                            '__name:=neato_sim_bench', '_world:=' + world, '_speed:=%g' % speed,
                            '_clock_every:=%d' % clock_every],
                           env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    last = {}

    def on_clock(msg):
        last['clock'] = (time.monotonic(), msg.clock.to_sec())

    sub = rospy.Subscriber('/clock', Clock, on_clock, queue_size=1)
    pub = rospy.Publisher('/cmd_vel', Twist, queue_size=1)
    try:
        deadline = time.monotonic() + MASTER_WAIT_S
        while 'clock' not in last and time.monotonic() < deadline:
            time.sleep(0.05)
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = float(CIRCLE_CMD[0]), float(CIRCLE_CMD[1])
        pub.publish(cmd)
        time.sleep(SETTLE_WALL_S)
        pub.publish(cmd)
        w0, s0 = last.get('clock', (time.monotonic(), 0.0))
        time.sleep(RUN_WALL_S)
        w1, s1 = last.get('clock', (w0, s0))
        factor = (s1 - s0) / (w1 - w0) if w1 > w0 else 0.0
        memory = peak_memory_mb(sim.pid)
    finally:
        sub.unregister()
        pub.unregister()
        stop(sim)
    return factor, memory


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--worlds', nargs='*', default=list(WORLDS))
    args = parser.parse_args()
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://localhost:%d' % port)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    try:
        import rospy
        time.sleep(1.0)
        subprocess.call(['rosparam', 'set', '/use_sim_time', 'true'], env=env)
        rospy.init_node('bench_sim', disable_signals=True)
        print('%-10s %-8s %-12s %10s %10s %10s' % ('world', 'speed', '/clock every', 'achieved',
                                                 'scan ms', 'peak MB'))
        for world in args.worlds:
            cost = scan_cost_ms(world)
            for speed, clock_every in RUNS:
                factor, memory = run_sim(world, speed, clock_every, env)
                label = 'max' if speed <= 0 else '%g' % speed
                print('%-10s %-8s %-12s %9.1fx %10.3f %10.1f' % (
                    world, label, '%d tick%s' % (clock_every, 's' if clock_every > 1 else ''),
                    factor, cost, memory), flush=True)
    finally:
        stop(master)


if __name__ == '__main__':
    main()
