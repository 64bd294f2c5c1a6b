"""A stop signal never deadlocks a node (ros_node): rospy's shutdown hooks run on a thread of
their own, not inside the signal handler on the main thread.

Found in CI: SIGINT came while the state machine's main thread held a lock (SMACH's transition
lock, or rospy's queued connection's) that a shutdown hook needed, and the node hung with the
robot on its last command. Each case runs in a child process (signals and rospy's shutdown
are process-wide), with no master: rospy's hooks and signal_shutdown need none.
"""
import os
import subprocess
import sys

import pytest

from conftest import SRC

CHILD_TIMEOUT_S = 20.0

HOOK_NEEDS_THE_MAIN_THREADS_LOCK = r'''
import os, signal, threading, time
import rospy
from warmup_project import ros_node

lock = threading.Lock()         # like SMACH's transition lock: not reentrant
ran = []
rospy.on_shutdown(lambda: (lock.acquire(), ran.append('hook'), lock.release()))
ros_node._take_signals()
with lock:                      # the main thread busy in a transition...
    os.kill(os.getpid(), signal.SIGINT)     # ...when Ctrl-C comes
    time.sleep(0.3)             # the handler has run by now, and must not have blocked
    assert ros_node.stop_requested(), 'the signal did not raise the flag'
    assert not ran, 'the hook ran while the main thread held its lock'
deadline = time.time() + 5.0
while not rospy.is_shutdown() and time.time() < deadline:
    time.sleep(0.01)
assert rospy.is_shutdown(), 'rospy was not shut down after the signal'
assert ran == ['hook'], ran
print('ok')
'''

SECOND_CTRL_C_INTERRUPTS = r'''
import os, signal, time
from warmup_project import ros_node

signal.signal(signal.SIGINT, ros_node._on_signal)   # its handler, not Python's default one
ros_node._signals.append((signal.SIGINT, time.time() - 10.0))
ros_node._stop.set()            # a first signal came 10 s ago, and the node is still running
try:
    os.kill(os.getpid(), signal.SIGINT)
    time.sleep(1.0)
except KeyboardInterrupt:
    print('ok')
'''


def run_child(code):
    env = dict(os.environ, PYTHONPATH=SRC + os.pathsep + os.environ.get('PYTHONPATH', ''))
    env.pop('ROS_MASTER_URI', None)
    try:
        out = subprocess.run(['/usr/bin/python3', '-c', code], env=env, timeout=CHILD_TIMEOUT_S,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True)
    except subprocess.TimeoutExpired:
        pytest.fail('the child hung (a deadlock in the shutdown)')
    return out


def test_a_shutdown_hook_waits_for_the_main_threads_lock_instead_of_deadlocking():
    pytest.importorskip('rospy')
    out = run_child(HOOK_NEEDS_THE_MAIN_THREADS_LOCK)
    assert out.returncode == 0 and out.stdout.strip().endswith('ok'), out.stdout


def test_ctrl_c_again_interrupts_a_node_that_did_not_end():
    pytest.importorskip('rospy')
    out = run_child(SECOND_CTRL_C_INTERRUPTS)
    assert out.returncode == 0 and out.stdout.strip().endswith('ok'), out.stdout


if __name__ == '__main__':
    sys.exit(pytest.main([__file__, '-q']))
