#!/usr/bin/python3
"""Student-style person follower: drives to the nearest point in front, +-45 degrees.

ranges[i] is i degrees counter-clockwise from the front, so the window is indices 0..45
and 315..359. 0.0 (the Neato) and inf/nan (Gazebo) are no return. Proportional on the
bearing and on the distance, keeping 0.8 m; with nothing in the window, it stops.
"""
import math

import rospy
from geometry_msgs.msg import Twist
from sensor_msgs.msg import LaserScan

FOLLOW = 0.8      # m
K_LIN = 0.6       # m/s per m
K_ANG = 1.5       # rad/s per rad
MAX_LIN = 0.3


def on_scan(scan):
    best, best_angle = None, 0.0
    for i in list(range(0, 46)) + list(range(315, 360)):
        r = scan.ranges[i]
        if math.isnan(r) or math.isinf(r) or r == 0.0 or r < scan.range_min:
            continue
        if best is None or r < best:
            best, best_angle = r, math.radians(i if i <= 180 else i - 360)
    cmd = Twist()
    if best is not None:
        cmd.linear.x = max(-MAX_LIN, min(MAX_LIN, K_LIN * (best - FOLLOW)))
        cmd.angular.z = K_ANG * best_angle
    pub.publish(cmd)


if __name__ == '__main__':
    rospy.init_node('nearest_person_follower')
    pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
    rospy.Subscriber('scan', LaserScan, on_scan)
    rospy.on_shutdown(lambda: pub.publish(Twist()))
    rospy.spin()
