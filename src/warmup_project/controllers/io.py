"""A controller's link to the world: its clock, its topics, its params and TF.

Every controller (and the state machine) talks to the robot through one of these, given
at construction. Under ROS it is RosIO: rospy's clock, publishers, subscribers and a TF
buffer. The evaluator's lockstep runner (evaluate/lockstep.py) gives a LockstepIO of the
same shape, whose clock is the simulator's and whose rate.sleep() steps the simulator, so
the very same controller objects run without a master. Nothing in a behaviour knows which.

The interface (duck-typed, both classes have it):
  now_s()                              the current time, s (ROS time: sim time in the simulator)
  rate(hz)                             an object with sleep(), paced on that clock
  is_shutdown()                        true once the run is over
  on_shutdown(fn)                      call fn when it ends
  get_param(name, default)             a parameter's value
  publisher(topic, msg_type, latch)    an object with publish(msg)
  subscribe(topic, msg_type, callback) a typed subscription (the latest message; the bump's few)
  timer(period_s, fn)                  call fn() every period_s (a status line)
  listen_tf()                          start receiving transforms (before the first look-up)
  transform(target, source)            (x, y, yaw) of frame source in frame target, or None
A subscription's handle has unregister().
"""
import rospy
import tf2_ros

from warmup_project import ros_node
from warmup_project.geometry import yaw_from_quaternion

TF_TIMEOUT_S = 0.05       # how long one TF look-up may wait
QUEUE_SIZE = 1            # controllers want the latest message, not a backlog...
QUEUE_SIZES = {'bump': 5}  # ...but a bump's presses are short: keep a few


class RosIO(object):
    """The ROS side: rospy's clock and transport (after rospy.init_node)."""

    def __init__(self):
        self._tf_buffer = None
        self._tf_listener = None

    def now_s(self):
        return rospy.get_time()

    def rate(self, hz):
        return rospy.Rate(hz)

    def is_shutdown(self):
        # a stop signal ends the loops at once, before rospy's own shutdown (ros_node)
        return ros_node.is_shutdown()

    def on_shutdown(self, fn):
        rospy.on_shutdown(fn)

    def get_param(self, name, default):
        return rospy.get_param(name, default)

    def publisher(self, topic, msg_type, latch=False):
        return rospy.Publisher(topic, msg_type, queue_size=QUEUE_SIZE, latch=latch)

    def subscribe(self, topic, msg_type, callback):
        return rospy.Subscriber(topic, msg_type, callback,
                                queue_size=QUEUE_SIZES.get(topic, QUEUE_SIZE))

    def timer(self, period_s, fn):
        return rospy.Timer(rospy.Duration(period_s), lambda _event: fn(), reset=True)

    def listen_tf(self):
        if self._tf_buffer is None:
            self._tf_buffer = tf2_ros.Buffer()
            self._tf_listener = tf2_ros.TransformListener(self._tf_buffer)

    def transform(self, target_frame, source_frame):
        if self._tf_buffer is None:
            return None
        try:
            t = self._tf_buffer.lookup_transform(target_frame, source_frame, rospy.Time(0),
                                                 rospy.Duration(TF_TIMEOUT_S))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.InvalidArgumentException):
            return None
        tr, q = t.transform.translation, t.transform.rotation
        return (tr.x, tr.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))
