"""bump_relay: a 2017-2018 driver's bump (neato_node/Bump) as the Noetic driver's type.

The nodes of this package subscribe to bump as std_msgs/Int8MultiArray, the type of the
Noetic driver. The 2017-2018 driver, and every recording in ../shared/bags, publishes
neato_node/Bump instead (four uint8 fields). This relay subscribes to the old type and
publishes the same four switches in the new one:

    bump_2017 (neato_node/Bump)  ->  bump (std_msgs/Int8MultiArray, [leftFront, leftSide,
                                        rightFront, rightSide], 0 or 1)

Playing a recording into the nodes:
    rosrun warmup_project bump_relay &
    rosbag play --clock BAG /bump:=/bump_2017
A robot with the 2017 driver: the launch files' `bump_2017:=true` starts it with the
robot's /bump as its input. The message class comes from the type's definition
(neato.bump_2017_type), so no neato_node package is needed. No params.
"""
import rospy
from std_msgs.msg import Int8MultiArray

from warmup_project import neato, ros_node

QUEUE_SIZE = 10
WARN_PERIOD_S = 2.0


class BumpRelay(object):
    def __init__(self):
        self.pub = rospy.Publisher('bump', Int8MultiArray, queue_size=QUEUE_SIZE)
        rospy.Subscriber('bump_2017', neato.bump_2017_type(), self.on_bump,
                         queue_size=QUEUE_SIZE)

    def on_bump(self, msg):
        try:
            values = neato.bump_to_values(neato.bump_from_msg(msg))
        except (AttributeError, TypeError, ValueError) as err:
            rospy.logwarn_throttle(WARN_PERIOD_S, 'bump_relay: bump refused: %s' % err)
            return
        self.pub.publish(Int8MultiArray(data=values))


def main():
    def build():
        BumpRelay()
        return ros_node.spin
    ros_node.run_node('bump_relay', build)
