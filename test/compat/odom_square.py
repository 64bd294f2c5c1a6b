#!/usr/bin/python3
"""Student-style square: four 1 m sides by odometry waypoints, then stop and exit.

The corners are put in the odom frame from the first pose (odometry does not start at 0):
turn to face the next corner, drive to it with a proportional heading correction, repeat.
"""
import math
import sys

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

SIDE = 1.0
pose = None


def on_odom(msg):
    global pose
    q = msg.pose.pose.orientation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    pose = (msg.pose.pose.position.x, msg.pose.pose.position.y, yaw)


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def main():
    rospy.init_node('odom_square')
    pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
    rospy.Subscriber('odom', Odometry, on_odom)
    rospy.on_shutdown(lambda: pub.publish(Twist()))
    rate = rospy.Rate(20)
    while pose is None and not rospy.is_shutdown():
        rate.sleep()
    x0, y0, th0 = pose
    corners = []
    for k, (fx, fy) in enumerate([(1, 0), (1, 1), (0, 1), (0, 0)]):
        corners.append((x0 + SIDE * (fx * math.cos(th0) - fy * math.sin(th0)),
                        y0 + SIDE * (fx * math.sin(th0) + fy * math.cos(th0))))
    for gx, gy in corners:
        while not rospy.is_shutdown():            # turn to face the corner
            x, y, th = pose
            err = wrap(math.atan2(gy - y, gx - x) - th)
            if abs(err) < 0.02:
                break
            cmd = Twist()
            cmd.angular.z = max(-1.0, min(1.0, 2.0 * err))
            if abs(cmd.angular.z) < 0.15:
                cmd.angular.z = math.copysign(0.15, err)
            pub.publish(cmd)
            rate.sleep()
        while not rospy.is_shutdown():            # drive to it
            x, y, th = pose
            d = math.hypot(gx - x, gy - y)
            along = (gx - x) * math.cos(th) + (gy - y) * math.sin(th)
            if d < 0.01 or along < 0.0:           # there, or just past it
                break
            cmd = Twist()
            cmd.linear.x = min(0.25, max(0.05, 0.8 * d))
            cmd.angular.z = 1.5 * wrap(math.atan2(gy - y, gx - x) - th) if d > 0.05 else 0.0
            pub.publish(cmd)
            rate.sleep()
        pub.publish(Twist())
    pub.publish(Twist())
    rospy.sleep(0.5)
    return 0 if not rospy.is_shutdown() else 1


if __name__ == '__main__':
    sys.exit(main())
