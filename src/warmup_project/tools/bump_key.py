"""bump_key: press the simulated robot's bumper from the keyboard of the demo's terminal.

Reads single keys from the terminal roslaunch runs in (the headless demo's): `b` or the
space bar calls the simulator's sim/press_bump service (both front switches closed for
0.2 s), exactly as `rosservice call /sim/press_bump` does. Anything else is ignored. Without
a terminal (a test, a pipe) it says so once and waits, doing nothing. It publishes no
command, so it never moves the robot itself.

Params (read once):
  ~keys (default 'b ')          the keys that press the bumper
  ~poll_s (default 0.05)        how often the keyboard is looked at, s
"""
import os
import select
import sys
import termios
import tty

import rospy
from std_srvs.srv import Trigger

from warmup_project import ros_node
from warmup_project.params import Param, read_params

PARAMS = (
    Param('keys', 'b ', 'the keys that press the bumper'),
    Param('poll_s', 0.05, 'keyboard poll period, s', low=0.01, high=1.0),
)
SERVICE = 'sim/press_bump'
SERVICE_WAIT_S = 5.0
HINT = 'bump_key: press b or the space bar in this terminal to bump the robot'


def wanted(key, keys):
    """Pure: does this key press the bumper?"""
    return bool(key) and key in keys


def press(proxy):
    try:
        rospy.wait_for_service(SERVICE, timeout=SERVICE_WAIT_S)
        answer = proxy()
        rospy.loginfo('bump_key: %s' % answer.message)
    except (rospy.ServiceException, rospy.ROSException) as err:
        rospy.logwarn('bump_key: %s not answering: %s' % (SERVICE, err))


def run(params, stream):
    proxy = rospy.ServiceProxy(SERVICE, Trigger)
    if not stream.isatty():
        rospy.loginfo('bump_key: standard input is not a terminal; use '
                      '`rosservice call /%s` to bump the robot' % SERVICE)
        ros_node.spin()
        return
    saved = termios.tcgetattr(stream)
    try:
        tty.setcbreak(stream.fileno())
        rospy.loginfo(HINT)
        while not ros_node.is_shutdown():
            ready, _, _ = select.select([stream], [], [], params.poll_s)
            if ready:
                key = os.read(stream.fileno(), 1).decode('utf-8', 'replace')
                if wanted(key, params.keys):
                    press(proxy)
    finally:
        termios.tcsetattr(stream, termios.TCSADRAIN, saved)


def main():
    def build():
        params = read_params(PARAMS, rospy.get_param)
        return lambda: run(params, sys.stdin)
    ros_node.run_node('bump_key', build)
