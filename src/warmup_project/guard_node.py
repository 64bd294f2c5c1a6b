"""cmd_guard: the command watchdog between the controllers and the robot (logic in guard.py).

Subscribes cmd_vel_in (Twist, the controllers' commands) and bump (std_msgs/Int8MultiArray;
a 2017 driver's through bump_relay);
publishes cmd_vel (to the robot). Params (read once):
  ~timeout_s (default 0.5)          stop the robot when no command came for this long
  ~max_linear_mps (default 0.3)     clamp
  ~max_angular_radps (default 2.42) clamp
  ~rate_hz (default 20)             how often the timeout is checked
"""

import threading

import rospy
from geometry_msgs.msg import Twist
from std_msgs.msg import Int8MultiArray

from warmup_project import neato, ros_node
from warmup_project.controllers.io import TopicTypeCheck
from warmup_project.guard import CommandGuard, STOP
from warmup_project.params import Param, read_params

PARAMS = (
    Param('timeout_s', 0.5, 'stop when no command came for this long, s', low=0.05, high=10.0),
    Param('max_linear_mps', neato.MAX_LINEAR_MPS, 'clamp, m/s', low=0.0,
          high=neato.MAX_LINEAR_MPS, low_open=True),
    Param('max_angular_radps', neato.MAX_ANGULAR_RADPS, 'clamp, rad/s', low=0.0,
          high=neato.MAX_ANGULAR_RADPS, low_open=True),
    Param('rate_hz', 20.0, 'timeout check rate, Hz', low=1.0, high=200.0),
)
WARN_PERIOD_S = 2.0
BUMP_QUEUE_SIZE = 5         # a press is short: keep a few


class GuardNode(object):
    def __init__(self, params):
        self.params = params
        self.guard = CommandGuard(params.timeout_s, params.max_linear_mps,
                                  params.max_angular_radps)
        self.pub = rospy.Publisher('cmd_vel', Twist, queue_size=1)
        # the guard's decision and its send are one step, taken by one thread at a time (the
        # command and bump callbacks, the timeout loop, the shutdown hook): a command decided
        # with the bumper open must not go out after the bump's stop, nor a late command
        # after the timeout's stop while the guard believes itself timed out
        self._send_lock = threading.RLock()
        self.types = TopicTypeCheck()       # a bump of another type is an error, said
        self.types.watch(rospy.Subscriber('cmd_vel_in', Twist, self.on_command, queue_size=1),
                         Twist)
        self.types.watch(rospy.Subscriber('bump', Int8MultiArray, self.on_bump,
                                          queue_size=BUMP_QUEUE_SIZE), Int8MultiArray)
        rospy.on_shutdown(lambda: self.send(STOP))

    def send(self, command):
        """Publish command; once a stop signal came (or the shutdown began), a stop. The check and the send are one
        step, so a command forwarded as the signal comes cannot follow the hook's stop."""
        with self._send_lock:
            if ros_node.is_shutdown():
                command = STOP
            msg = Twist()
            msg.linear.x, msg.angular.z = command
            try:
                self.pub.publish(msg)
            except rospy.ROSException:
                pass

    def on_command(self, msg):
        with self._send_lock:
            command, why = self.guard.on_command(rospy.get_time(), msg.linear.x, msg.angular.z)
            self.send(command)
        if why:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'cmd_guard: ' + why)

    def on_bump(self, msg):
        try:
            bump = neato.bump_from_msg(msg)
        except (AttributeError, TypeError, ValueError) as err:   # malformed: never fatal
            rospy.logwarn_throttle(WARN_PERIOD_S, 'cmd_guard: bump refused: %s' % err)
            return
        with self._send_lock:
            command = self.guard.on_bump(bump)
            if command is not None:
                self.send(command)
        if command is not None:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'cmd_guard: front bumper pressed: '
                                   'forward motion stopped')

    def spin(self):
        rate = rospy.Rate(self.params.rate_hz)
        while not ros_node.is_shutdown():
            with self._send_lock:
                stopped = self.guard.on_tick(rospy.get_time()) is not None
                if stopped:
                    self.send(STOP)
            if stopped:
                rospy.logwarn('cmd_guard: no command for %.2f s: robot stopped'
                              % self.params.timeout_s)
            try:
                rate.sleep()
            except rospy.ROSTimeMovedBackwardsException:
                rate = rospy.Rate(self.params.rate_hz)
            except rospy.ROSInterruptException:
                break
        self.send(STOP)


def main():
    ros_node.run_node('cmd_guard', lambda: GuardNode(read_params(PARAMS, rospy.get_param)).spin)
