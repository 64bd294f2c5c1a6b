#!/usr/bin/python3
"""Student-style wall follower: keeps a wall on the right at 0.5 m with two fixed beams.

ranges[270] looks straight right, ranges[315] looks 45 degrees ahead of it. From the two
points the law gets the wall's angle and the distance to it, and steers proportionally.
A beam that reads 0.0 (the Neato) or inf/nan (Gazebo) is no reading: the last good one is
kept for a little while, then the robot just drives on straight.
"""
import math

import rospy
from geometry_msgs.msg import Twist
from sensor_msgs.msg import LaserScan

TARGET = 0.5      # m from the wall
SPEED = 0.2       # m/s
K_DIST = 1.5      # rad/s per m of distance error
K_ANGLE = 1.5     # rad/s per rad of angle error
HOLD = 1.0        # s a missing beam keeps its last value


class WallFollower(object):
    def __init__(self):
        rospy.init_node('wall_follower_2beam')
        self.pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        self.last = {270: None, 315: None}
        self.seen = {270: 0.0, 315: 0.0}
        rospy.Subscriber('scan', LaserScan, self.on_scan)
        rospy.on_shutdown(self.stop)

    def good(self, r, scan):
        return not (math.isnan(r) or math.isinf(r) or r == 0.0 or r < scan.range_min
                    or r > scan.range_max)

    def on_scan(self, scan):
        now = rospy.get_time()
        for i in (270, 315):
            if self.good(scan.ranges[i], scan):
                self.last[i], self.seen[i] = scan.ranges[i], now
        cmd = Twist()
        cmd.linear.x = SPEED
        a, b = self.last[270], self.last[315]
        if a is not None and b is not None and now - min(self.seen.values()) < HOLD:
            s = math.sqrt(0.5)
            angle = math.atan2(a - b * s, b * s)     # > 0: heading into the wall
            dist = a * math.cos(angle)
            cmd.angular.z = K_ANGLE * angle - K_DIST * (dist - TARGET)
            cmd.angular.z = max(-1.0, min(1.0, cmd.angular.z))
        self.pub.publish(cmd)

    def stop(self):
        self.pub.publish(Twist())


if __name__ == '__main__':
    WallFollower()
    rospy.spin()
