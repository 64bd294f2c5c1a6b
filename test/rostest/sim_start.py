#!/usr/bin/python3
"""neato_sim's start-up and shutdown: the speed factor (launched at 10) really shortens wall
time; a bad parameter or a broken world ends the node with a non-zero exit and a message
naming it; SIGINT ends a running node promptly and cleanly, every time (SHUTDOWNS starts)."""
import os
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
BROKEN = os.path.join(HERE, '..', 'data', 'worlds')
SPEED = 10.0
SIM_S = 3.0
# A loaded 2-core machine may run slower than asked; half the factor still proves the point
MIN_ACHIEVED = 0.5 * SPEED
RUN_SIM = 'from warmup_project.sim.node import main; main()'
START_WALL_S = 30
SHUTDOWNS = 100           # in a row, each node flat out beside the running simulator at 10x
# the loop stops at its next tick, rospy shuts down and the node exits: 0.12 s idle (0.8 s
# before ros_node.init_node woke rospy's registration thread, which slept 0.5 s of it, and
# neato_sim skipped the interpreter's teardown, 0.15 s more)
SIGINT_EXIT_S = 1.0
POLL_S = 0.02


def run_sim(*args):
    """Run another neato_sim with these args; (exit code, output).

    Each run has its own node name: `_param:=value` stays on the parameter server.
    """
    run_sim.count += 1
    cmd = [sys.executable, '-c', RUN_SIM, '__name:=neato_sim_refused_%d' % run_sim.count] \
        + list(args)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=START_WALL_S, universal_newlines=True)
    return proc.returncode, proc.stdout


run_sim.count = 0


class TestStart(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_start')
        simtest.wait_for_sim()

    def test_speed_factor_shortens_wall_time(self):
        wall_s, sim_s = simtest.wall_seconds_for(SIM_S)
        self.assertGreaterEqual(sim_s, SIM_S)
        achieved = sim_s / wall_s
        self.assertGreater(achieved, MIN_ACHIEVED, 'achieved %.1fx of %gx' % (achieved, SPEED))
        self.assertLess(achieved, 1.5 * SPEED, 'achieved %.1fx of %gx' % (achieved, SPEED))

    def check_refused(self, args, *words):
        code, out = run_sim(*args)
        self.assertNotEqual(code, 0, out)
        for word in words:
            self.assertIn(word, out)

    def test_bad_params_are_fatal(self):
        self.check_refused(['_tick_s:=5'], '~tick_s')
        self.check_refused(['_no_return:=nan'], '~no_return')
        self.check_refused(['_seed:=-3'], '~seed')
        self.check_refused(['_speed:=fast'], '~speed')

    def test_broken_worlds_are_fatal(self):
        self.check_refused(['_world:=' + os.path.join(BROKEN, 'unknown_key.yaml')],
                           'unknown_key.yaml', 'wall')
        self.check_refused(['_world:=' + os.path.join(BROKEN, 'robot_in_wall.yaml')],
                           'robot_in_wall.yaml', 'robot')
        self.check_refused(['_world:=no_such_world'], 'no_such_world.yaml')

    def test_sigint_always_ends_the_node(self):
        """Each run in its own namespace, its /clock remapped: the running simulator's tests
        see none of it. The node is interrupted once it publishes, at a random moment of its
        loop, flat out (speed 0: it is always in the middle of a tick)."""
        slow, took_s = [], []
        for k in range(SHUTDOWNS):
            ns = 'shutdown_%d' % k
            cmd = [sys.executable, '-c', RUN_SIM, '__name:=neato_sim', '__ns:=' + ns,
                   '/clock:=/%s/clock' % ns, '_speed:=0', '_world:=room']
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                odom = simtest.Recorder('/%s/odom' % ns, simtest.Odometry)
                odom.wait_for(1, timeout_wall_s=START_WALL_S)
                odom.unregister()
                time.sleep(POLL_S * (k % 5))
                proc.send_signal(signal.SIGINT)
                start = time.time()
                try:
                    proc.wait(timeout=10.0 * SIGINT_EXIT_S)
                except subprocess.TimeoutExpired:
                    pass
                took = time.time() - start
                took_s.append(took)
                if proc.poll() is None or took > SIGINT_EXIT_S:
                    slow.append((k, round(took, 2), proc.poll()))
            finally:
                if proc.poll() is None:
                    proc.kill()
                    proc.wait()
        took_s.sort()
        print('SIGINT to exit over %d runs: median %.2f s, worst %.2f s'
              % (len(took_s), took_s[len(took_s) // 2], took_s[-1]), flush=True)
        self.assertEqual(slow, [], 'runs that took longer than %g s to end (run, s, exit)'
                         % SIGINT_EXIT_S)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'sim_start', TestStart)
