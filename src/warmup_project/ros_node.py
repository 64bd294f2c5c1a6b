"""run_node, the one node skeleton; init_node: a node that ends soon after shutdown.

    def main():
        run_node('cmd_guard', lambda: GuardNode(read_params(PARAMS, rospy.get_param)).spin)

run_node(name, build) inits the node, calls build() (which reads the params and builds the
node, and returns its loop), then runs the loop. A param or world refused while building
ends the node with a fatal message naming it and exit status EXIT_REFUSED.

Every node of the package starts through init_node. rospy (1.15) takes about 0.6 s to shut a
node down however little it does, and on a loaded machine more. The cause is its
registration thread (rospy.impl.registration.RegManager.run): it waits on a condition
with a 0.5 s timeout and loops while rospy is not shut down. rospy's shutdown wakes it
(RegManager.cleanup notifies the condition) *before* it raises the shutdown flag, so the
thread goes back to sleep for another 0.5 s, and signal_shutdown then waits for it to end.
The hook added here wakes it again once the flag is up: it sees the shutdown and ends at
once. (What is left: rospy's fixed 0.1 s pause at the end of signal_shutdown.)

Signals. rospy's own SIGINT/SIGTERM handler runs the shutdown hooks inside the signal
handler, that is on the main thread, in the middle of whatever the main thread was doing.
A hook that publishes (every node's zero Twist) or preempts the state machine then waits
for a lock the interrupted code holds: rospy's queued connection's, or SMACH's transition
lock. The node hangs until it is killed, the robot on its last command (seen once in CI:
SIGINT 3 ms after the fsm entered DRIVE_SQUARE). So init_node replaces that handler: a
signal only raises a flag (stop_requested(), which RosIO.is_shutdown() reads, so every
loop ends at its next turn and stops the robot itself, with ROS still up), and a thread
started for the purpose then calls rospy.signal_shutdown (once the loop has returned, after
SHUTDOWN_GRACE_WALL_S, or as soon as sim time stands still: a loop asleep on a simulator's
clock that has stopped cannot end), whose hooks wait for those locks like any other thread.
Loops check is_shutdown() here, or RosIO's; spin() replaces rospy.spin(). The first shutdown
hook raises a flag they read too, for a shutdown that is not a signal (`rosnode kill`). Ctrl-C
again, once the grace is over, raises KeyboardInterrupt, for a node that will not end.
"""
import signal
import sys
import threading
import time

import rospy
import rospy.core
import rospy.rostime
from rospy.impl.registration import RegManager, get_registration_listeners

from warmup_project.params import ParamError
from warmup_project.world import WorldError

EXIT_REFUSED = 2                # a node that refused its params or its world


def _registration_managers():
    """rospy's RegManager of this process (listening for registrations once it registered)."""
    listeners = get_registration_listeners()
    with listeners.lock:
        return [l for l in listeners.listeners if isinstance(l, RegManager)]


def _wake(managers):
    def hook(_reason):
        for manager in managers:
            with manager.cond:
                manager.cond.notify_all()
    return hook


def _wake_sleepers(_reason):
    """A thread in rospy.sleep on sim time wakes on each /clock message, or after 0.5 s: once
    the shutdown has closed /clock, wake it now to see the shutdown."""
    cond = rospy.rostime.get_rostime_cond()
    with cond:
        cond.notify_all()


SHUTDOWN_GRACE_WALL_S = 2.0     # how long a node's loop has to end before rospy shuts down
CLOCK_STALL_WALL_S = 0.3        # ...unless sim time stood still this long (the sim has gone)
SHUTDOWN_POLL_WALL_S = 0.05
SHUTDOWN_JOIN_WALL_S = 5.0      # how long a node's end waits for rospy's hooks to finish
SPIN_POLL_WALL_S = 0.05
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)   # Ctrl-C, kill, the terminal
                                                                # closed (an ssh link dropped)
_stop = threading.Event()       # a stop signal came
_ending = threading.Event()     # rospy's shutdown has begun, however it was asked for
_loop_done = threading.Event()  # the node's loop has returned
_signals = []                   # (signal number, wall time) of the first stop signal
_shutdown_thread = []           # the thread that shuts rospy down once a signal came


def stop_requested():
    """True from the moment SIGINT or SIGTERM arrived (before rospy is shut down)."""
    return _stop.is_set()


def is_shutdown():
    """What a node's loop checks: a stop signal came, or rospy's shutdown has begun (a signal,
    `rosnode kill`, a node of the same name, the node's own end)."""
    return _stop.is_set() or _ending.is_set() or rospy.is_shutdown()


def spin():
    """rospy.spin() that also ends on a stop signal."""
    while not is_shutdown():
        rospy.rostime.wallsleep(SPIN_POLL_WALL_S)


def _on_signal(signum, _frame):
    # runs on the main thread, between two of its bytecodes: take no lock it may hold
    if _stop.is_set():
        # Ctrl-C again, once the node has had its time to end: it will not
        if signum == signal.SIGINT and time.time() - _signals[0][1] > SHUTDOWN_GRACE_WALL_S:
            raise KeyboardInterrupt
        return
    _signals.append((signum, time.time()))
    _stop.set()


def _sim_time_s():
    """ROS time on a simulated clock, or None (the wall clock, or rospy not initialised)."""
    try:
        return None if rospy.rostime.is_wallclock() else rospy.get_time()
    except rospy.ROSException:
        return None


def _shut_down_once_signalled():
    _stop.wait()
    # the loop ends first, with ROS still up, so that its own last words (a zero Twist, the
    # machine's outcome) go out: rospy closes every topic before it raises its shutdown flag,
    # and a publish in between fails. A loop asleep on sim time cannot end once the
    # simulator has stopped its clock (roslaunch stops every node at once): then at once.
    deadline = time.time() + SHUTDOWN_GRACE_WALL_S
    sim_s, since = _sim_time_s(), time.time()
    while not _loop_done.wait(SHUTDOWN_POLL_WALL_S) and time.time() < deadline:
        if _sim_time_s() != sim_s:
            sim_s, since = _sim_time_s(), time.time()
        elif sim_s is not None and time.time() - since > CLOCK_STALL_WALL_S:
            break
    rospy.signal_shutdown('signal-%d' % _signals[0][0])


def _take_signals():
    """Signals raise the flag; a thread of ours shuts rospy down (module docstring)."""
    thread = threading.Thread(target=_shut_down_once_signalled, name='signal_shutdown',
                              daemon=True)
    thread.start()
    _shutdown_thread.append(thread)
    for signum in STOP_SIGNALS:
        if signum == signal.SIGHUP and signal.getsignal(signum) is signal.SIG_IGN:
            continue            # nohup's: a node started so outlives its terminal
        signal.signal(signum, _on_signal)


def init_node(name, **kwargs):
    """rospy.init_node(name, **kwargs), then the prompt-shutdown hook (module docstring).

    Unless disable_signals is given (a node handling its own), a stop signal is taken as
    the module docstring says."""
    own_signals = 'disable_signals' not in kwargs
    kwargs.setdefault('disable_signals', True)
    rospy.init_node(name, **kwargs)
    # the first of the shutdown hooks: from here on the loops and the command publishers
    # send stops (the others, the controllers' zero Twists, come after it)
    rospy.on_shutdown(_ending.set)
    if own_signals:
        _take_signals()
    managers = _registration_managers()
    if managers:
        rospy.core.add_shutdown_hook(_wake(managers))
    rospy.core.add_shutdown_hook(_wake_sleepers)


def run_node(name, build, refused=(ParamError, WorldError), **init_kwargs):
    """init_node(name, **init_kwargs); loop = build(); return loop(). An exception of a type
    in refused from build() is logged as fatal, naming the node, and exits EXIT_REFUSED."""
    init_node(name, **init_kwargs)
    try:
        loop = build()
    except refused as err:
        rospy.logfatal('%s: %s' % (name, err))
        sys.exit(EXIT_REFUSED)
    try:
        return loop()
    finally:
        _loop_done.set()
        if stop_requested():    # let rospy's hooks (the zero Twists) finish before the exit
            for thread in _shutdown_thread:
                thread.join(SHUTDOWN_JOIN_WALL_S)
