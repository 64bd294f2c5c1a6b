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
                                       (RosIO: one whose topic is published with another
                                       type is logged as an error: TopicTypeCheck)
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
TYPE_CHECK_S = 5.0        # how often the master is asked what types our topics carry
TYPE_HINTS = {            # what to do about a known mismatch
    'neato_node/Bump': 'a 2017-2018 driver: start with bump_2017:=true (bump_relay turns it '
                       'into std_msgs/Int8MultiArray)',
}
QUEUE_SIZE = 1            # controllers want the latest message, not a backlog...
QUEUE_SIZES = {'bump': 5}  # ...but a bump's presses are short: keep a few


class RosIO(object):
    """The ROS side: rospy's clock and transport (after rospy.init_node)."""

    def __init__(self):
        self._tf_buffer = None
        self._tf_listener = None
        self._types = TopicTypeCheck()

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
        sub = rospy.Subscriber(topic, msg_type, callback,
                               queue_size=QUEUE_SIZES.get(topic, QUEUE_SIZE))
        return self._types.watch(sub, msg_type)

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


class TopicTypeCheck(object):
    """Asks the master every TYPE_CHECK_S what types the watched subscriptions' topics carry,
    and logs an error, once each, for one published with another type: rospy refuses such a
    connection and says so only in its log file, so a robot whose driver publishes the bump
    as another type would never see a press, and nothing would say why."""

    def __init__(self):
        self.subscribed = {}        # resolved topic -> the type read ('pkg/Type')
        self.reported = set()       # (topic, their type) already logged
        self._timer = None

    def watch(self, sub, msg_type):
        """Watch the rospy.Subscriber sub (of msg_type); returns sub."""
        self.subscribed[sub.resolved_name] = msg_type._type
        if self._timer is None:
            self._timer = rospy.Timer(rospy.Duration(TYPE_CHECK_S), lambda _event: self.check(),
                                      reset=True)     # (a sim reset sends time back)
        return sub

    def check(self):
        try:
            published = rospy.get_published_topics()
        except Exception as err:            # the master gone: nothing to say now
            rospy.logdebug('type check: %s' % err)
            return
        for topic, ours, theirs in mismatched_types(self.subscribed, published):
            if (topic, theirs) not in self.reported:
                self.reported.add((topic, theirs))
                hint = TYPE_HINTS.get(theirs)
                rospy.logerr('%s is published as %s, this node reads %s: nothing arrives%s'
                             % (topic, theirs, ours, ' (%s)' % hint if hint else ''))


def mismatched_types(subscribed, published):
    """[(topic, our type, their type)]: the topics of subscribed ({resolved name: type}) that
    published ([(name, type)], as the master lists them) carries with another type."""
    return [(name, subscribed[name], kind) for name, kind in published
            if name in subscribed and kind != subscribed[name]]
