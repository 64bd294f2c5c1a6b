"""The package installed like any ROS package: `catkin_make install` in a workspace made the
way the Makefile's `build` makes ws/ (a folder of links to the checkout's parts), then
sim.launch and fsm.launch started from the install space alone (rviz:=false): /odom and
/scan arrive, fsm/state is published, and roslaunch shuts down cleanly on SIGINT.

Not a unit test of pure code: it needs catkin and roslaunch, and is skipped without them.
It starts its own master on a free port (roslaunch -p), so it meets no other test's, and
always kills its roslaunch (and so the master it started). About a minute on this machine.
"""
import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import time

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PYTHON = '/usr/bin/python3'     # ROS's interpreter, whatever runs pytest
BUILD_TIMEOUT_S = 600
START_TIMEOUT_S = 90            # from roslaunch to the first /odom, /scan and fsm/state
LISTEN_S = 4.0                  # then count the messages of this many wall seconds
STOP_TIMEOUT_S = 30

pytestmark = pytest.mark.skipif(
    shutil.which('catkin_make') is None or shutil.which('roslaunch') is None,
    reason='catkin_make or roslaunch not installed (tools/install_deps.sh installs them)')

# The environment a sourced workspace leaves behind: cleared so that only the install
# space is seen (make test runs this tier with ws/devel sourced); and an outer make's
# (`catkin_make run_tests` runs this tier from make).
ROS_VARIABLES = ('ROS_PACKAGE_PATH', 'CMAKE_PREFIX_PATH', 'PYTHONPATH', 'LD_LIBRARY_PATH',
                 'PKG_CONFIG_PATH', 'ROS_MASTER_URI', 'ROS_ROOT', 'ROS_ETC_DIR',
                 'ROSLISP_PACKAGE_DIRECTORIES', 'ROS_HOME', 'ROS_LOG_DIR', 'ROS_TEST_RESULTS_DIR',
                 'MAKEFLAGS', 'MAKELEVEL', 'MFLAGS')

# Listens to the launched nodes from a process of its own (rospy once per process):
# prints {"odom": n, "scan": n, "state": "..."} after LISTEN_S s of messages.
LISTENER = r'''
import json, sys, time
import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
start_timeout_s, listen_s, want_state = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3] == '1'
rospy.init_node('install_space_listener', anonymous=True, disable_signals=True)
seen = {'odom': 0, 'scan': 0, 'state': None}
def count(key):
    def cb(msg):
        seen[key] += 1
    return cb
def state(msg):
    seen['state'] = msg.data
rospy.Subscriber('/odom', Odometry, count('odom'))
rospy.Subscriber('/scan', LaserScan, count('scan'))
if want_state:
    rospy.Subscriber('/fsm/state', String, state)
deadline = time.time() + start_timeout_s          # wall time: sim time may not run yet
while time.time() < deadline and not (seen['odom'] and seen['scan'] and
                                      (seen['state'] or not want_state)):
    time.sleep(0.1)
first = dict(seen)
time.sleep(listen_s)
seen['odom'] -= first['odom']
seen['scan'] -= first['scan']
seen['ready'] = bool(first['odom'] and first['scan'] and (first['state'] or not want_state))
print(json.dumps(seen))
sys.stdout.flush()
rospy.signal_shutdown('done')
'''


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def package_parts():
    with open(os.path.join(ROOT, 'Makefile')) as f:
        m = re.search(r'^PACKAGE_PARTS\s*:=\s*(.+)$', f.read(), re.M)
    assert m, 'the Makefile has no PACKAGE_PARTS line'
    return m.group(1).split()


def clean_env(tmp):
    env = {k: v for k, v in os.environ.items() if k not in ROS_VARIABLES}
    env['ROS_HOME'] = os.path.join(tmp, 'ros_home')
    env['PYTHONDONTWRITEBYTECODE'] = '1'
    env.pop('DISPLAY', None)
    return env


def in_install_space(ws, command):
    """bash -c 'source install/setup.bash && command'."""
    return ['bash', '-c', 'source %s && %s' % (os.path.join(ws, 'install', 'setup.bash'), command)]


@pytest.fixture(scope='module')
def install_space(tmp_path_factory):
    """(workspace, env): the package built and installed in a fresh workspace of links."""
    ws = str(tmp_path_factory.mktemp('install_ws'))
    pkg = os.path.join(ws, 'src', 'warmup_project')
    os.makedirs(pkg)
    for part in package_parts():
        os.symlink(os.path.join(ROOT, part), os.path.join(pkg, part))
    env = clean_env(ws)
    log_path = os.path.join(ws, 'build.log')
    with open(log_path, 'w') as log:
        rc = subprocess.call(['catkin_make', '-C', ws, 'install', '-DPYTHON_EXECUTABLE=' + PYTHON,
                              '-DCATKIN_ENABLE_TESTING=OFF'], cwd=ws, env=env, stdout=log,
                             stderr=subprocess.STDOUT, timeout=BUILD_TIMEOUT_S)
    if rc != 0:
        with open(log_path) as f:
            pytest.fail('catkin_make install failed (%d):\n%s' % (rc, f.read()[-4000:]))
    return ws, env


def test_the_install_space_stands_alone(install_space):
    """The package's share directory, nodes and Python code all come from install/, and the
    share folders are copies, not links back into the checkout."""
    ws, env = install_space
    install = os.path.join(ws, 'install')
    out = subprocess.check_output(in_install_space(ws, (
        'rospack find warmup_project && %s -c "import warmup_project.world as w; '
        'print(w.__file__); print(w.worlds_dir()); print(\' \'.join(w.available_worlds()))"')
        % PYTHON), env=env, universal_newlines=True, timeout=60).split('\n')
    share, module, worlds, names = out[0], out[1], out[2], out[3].split()
    assert share == os.path.join(install, 'share', 'warmup_project')
    assert module.startswith(install + os.sep)
    assert worlds == os.path.join(share, 'worlds')
    assert {'room', 'fsm', 'person'} <= set(names)
    for folder in ('launch', 'rviz', 'worlds'):
        path = os.path.join(share, folder)
        assert os.path.isdir(path) and not os.path.islink(path), path
    assert os.path.isfile(os.path.join(share, 'rviz', 'warmup.rviz'))
    for script in ('neato_sim', 'fsm', 'cmd_guard', 'bag_report'):
        assert os.access(os.path.join(install, 'lib', 'warmup_project', script), os.X_OK)


def launch_and_listen(ws, env, launch, want_state, tmp):
    """Start `roslaunch -p PORT warmup_project LAUNCH rviz:=false`, listen, SIGINT it; returns
    (listener's dict, roslaunch's exit status, roslaunch's output)."""
    port = free_port()
    env = dict(env, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_IP='127.0.0.1')
    log_path = os.path.join(tmp, launch + '.log')
    log = open(log_path, 'w')
    proc = subprocess.Popen(in_install_space(ws, 'exec roslaunch -p %d warmup_project %s '
                                             'rviz:=false' % (port, launch)),
                            env=env, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)
    result, rc = None, None
    try:
        try:
            listen = subprocess.run(
                in_install_space(ws, 'exec %s -c %s %s %s %s' % (
                    PYTHON, shlex.quote(LISTENER), START_TIMEOUT_S, LISTEN_S,
                    '1' if want_state else '0')),
                env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                universal_newlines=True, timeout=START_TIMEOUT_S + LISTEN_S + 60)
            lines = [line for line in listen.stdout.splitlines() if line.startswith('{')]
            result = json.loads(lines[-1]) if lines else \
                {'listener_failed': listen.stderr[-2000:]}
        except subprocess.TimeoutExpired:   # e.g. no master ever came up: rospy waits
            result = {'listener_timed_out': True}
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                rc = proc.wait(timeout=STOP_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                rc = None
        else:
            rc = 'exited early with %s' % proc.returncode
    finally:
        stop_group(proc)
        log.close()
    with open(log_path) as f:
        output = f.read()
    return result, rc, output


def stop_group(proc):
    """SIGINT, then SIGTERM, then SIGKILL to roslaunch's process group, until it is gone."""
    for sig, wait_s in ((signal.SIGINT, 15), (signal.SIGTERM, 10), (signal.SIGKILL, 5)):
        try:
            os.killpg(proc.pid, 0)
        except (ProcessLookupError, PermissionError):
            break
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            break
        deadline = time.time() + wait_s
        while time.time() < deadline:
            proc.poll()
            try:
                os.killpg(proc.pid, 0)
            except ProcessLookupError:
                break
            time.sleep(0.2)
    proc.poll()


@pytest.mark.parametrize('launch, want_state', [('sim.launch', False), ('fsm.launch', True)])
def test_launch_from_the_install_space(install_space, tmp_path, launch, want_state):
    ws, env = install_space
    result, rc, output = launch_and_listen(ws, env, launch, want_state, str(tmp_path))
    where = '\n--- roslaunch output (last 3000 characters) ---\n' + output[-3000:]
    assert result.get('ready'), '%s: %s%s' % (launch, result, where)
    assert result['odom'] >= 5 and result['scan'] >= 2, '%s: %s%s' % (launch, result, where)
    if want_state:
        assert result['state'], where
    assert rc == 0, '%s: roslaunch after SIGINT: %r%s' % (launch, rc, where)
    assert 'Traceback' not in output, where
