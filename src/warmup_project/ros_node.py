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
"""
import sys

import rospy
import rospy.core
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


def init_node(name, **kwargs):
    """rospy.init_node(name, **kwargs), then the prompt-shutdown hook (module docstring)."""
    rospy.init_node(name, **kwargs)
    managers = _registration_managers()
    if managers:
        rospy.core.add_shutdown_hook(_wake(managers))


def run_node(name, build, refused=(ParamError, WorldError), **init_kwargs):
    """init_node(name, **init_kwargs); loop = build(); return loop(). An exception of a type
    in refused from build() is logged as fatal, naming the node, and exits EXIT_REFUSED."""
    init_node(name, **init_kwargs)
    try:
        loop = build()
    except refused as err:
        rospy.logfatal('%s: %s' % (name, err))
        sys.exit(EXIT_REFUSED)
    return loop()
