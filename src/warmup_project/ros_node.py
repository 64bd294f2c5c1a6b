"""init_node: rospy.init_node, and a node that ends within a fraction of a second of shutdown.

Every node of the package starts through here. rospy (1.15) takes about 0.6 s to shut a
node down however little it does, and on a loaded machine more. The cause is its
registration thread (rospy.impl.registration.RegManager.run): it waits on a condition
with a 0.5 s timeout and loops while rospy is not shut down. rospy's shutdown wakes it
(RegManager.cleanup notifies the condition) *before* it raises the shutdown flag, so the
thread goes back to sleep for another 0.5 s, and signal_shutdown then waits for it to end.
The hook added here wakes it again once the flag is up: it sees the shutdown and ends at
once. (What is left: rospy's fixed 0.1 s pause at the end of signal_shutdown.)
"""
import rospy
import rospy.core
from rospy.impl.registration import RegManager, get_registration_listeners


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
