#!/usr/bin/python3
"""Every topic of neato_sim: its type, frames, rate (in sim time) and the scan's layout, in
the profile the .test file names (~profile: neato, the real robot; gazebo, the course's)."""
import math
import os
import sys
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan, PointCloud2
from std_msgs.msg import Float32MultiArray, Int8MultiArray
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import simtest  # noqa: E402

TOPICS = {   # topic: (type, nominal sim-time rate Hz or None for latched)
    '/clock': (Clock, 100.0),
    '/odom': (Odometry, 20.0),
    '/scan': (LaserScan, 5.0),
    '/stable_scan': (LaserScan, 5.0),
    '/projected_stable_scan': (PointCloud2, 5.0),
    '/bump': (Int8MultiArray, 20.0),
    '/accel': (Float32MultiArray, 20.0),
    '/encoders': (Float32MultiArray, 20.0),
    '/sim/ground_truth': (Odometry, 20.0),
    '/sim/person': (PoseStamped, 20.0),
    '/sim/person_marker': (Marker, 5.0),
    '/sim/world': (MarkerArray, None),
}
RATE_TOLERANCE = 0.15
MEASURE_SIM_S = 3.0


class TestTopics(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_sim_topics')
        cls.gazebo = rospy.get_param('~profile', 'neato') == 'gazebo'
        cls.laser_frame = 'laser_link' if cls.gazebo else 'base_laser_link'
        cls.child_frame = 'base_footprint' if cls.gazebo else 'base_link'
        simtest.wait_for_sim()
        cls.recorders = {t: simtest.Recorder(t, ty, queue_size=1000) for t, (ty, _) in TOPICS.items()}
        for recorder in cls.recorders.values():      # every subscription connected
            recorder.wait_for(1)
        for topic, (_, hz) in TOPICS.items():
            if hz is not None:
                cls.recorders[topic].clear()
        simtest.sleep_sim(MEASURE_SIM_S)

    def test_types_on_the_master(self):
        types = dict(rosgraph.Master('/test').getTopicTypes())
        for topic, (msg_type, _) in TOPICS.items():
            self.assertEqual(types.get(topic), msg_type._type, topic)

    def test_rates_in_sim_time(self):
        for topic, (_, hz) in TOPICS.items():
            got = self.recorders[topic].snapshot()
            if hz is None:
                self.assertEqual(len(got), 1, topic + ' is latched, sent once')
                self.assertGreater(len(got[0][1].markers), 0, topic)
                continue
            self.assertGreater(len(got), 2, topic)
            span = got[-1][0] - got[0][0]
            rate = (len(got) - 1) / span
            self.assertAlmostEqual(rate, hz, delta=RATE_TOLERANCE * hz,
                                   msg='%s at %.1f Hz, want %.1f' % (topic, rate, hz))

    def test_scan_layout(self):
        scan = self.recorders['/scan'].latest()
        self.assertEqual(scan.header.frame_id, self.laser_frame)
        self.assertEqual(len(scan.ranges), 361)
        self.assertEqual(len(scan.intensities), 361)
        self.assertTrue(all(i == 10.0 for i in scan.intensities))
        self.assertAlmostEqual(scan.angle_min, -math.pi, places=5)
        self.assertAlmostEqual(scan.angle_max, math.pi, places=5)
        self.assertAlmostEqual(scan.angle_increment, math.pi / 180, places=6)
        self.assertAlmostEqual(scan.scan_time, 0.2, places=5)
        self.assertAlmostEqual(scan.range_min, 0.02, places=5)
        self.assertAlmostEqual(scan.range_max, 5.0, places=5)
        self.assertEqual(scan.ranges[360], scan.ranges[0])
        if self.gazebo:     # every beam that hits returns; nothing hit within range is +inf
            self.assertTrue(all(r == math.inf or 0.2 <= r <= 5.0 for r in scan.ranges))
            self.assertFalse(any(r == 0.0 for r in scan.ranges))
            self.assertGreater(sum(1 for r in scan.ranges if r != math.inf), 300,
                               'the person world is 6 m across: nearly every beam hits')
        else:
            self.assertTrue(all(r == 0.0 or 0.2 <= r <= 5.0 for r in scan.ranges))
            self.assertGreater(sum(1 for r in scan.ranges if r == 0.0), 100, 'noise drops beams')

    def test_frames_and_odometry(self):
        odom = self.recorders['/odom'].latest()
        self.assertEqual((odom.header.frame_id, odom.child_frame_id), ('odom', self.child_frame))
        self.assertEqual(odom.pose.covariance[0], 0.1)
        truth = self.recorders['/sim/ground_truth'].latest()
        self.assertEqual((truth.header.frame_id, truth.child_frame_id), ('world', 'base_link'))
        cloud = self.recorders['/projected_stable_scan'].latest()
        self.assertEqual(cloud.header.frame_id, 'odom')
        self.assertEqual([f.name for f in cloud.fields], ['x', 'y', 'z'])
        self.assertEqual(len(self.recorders['/bump'].latest().data), 4)
        accel = self.recorders['/accel'].latest().data
        self.assertEqual(len(accel), 3)
        self.assertAlmostEqual(accel[2], 1.0, delta=0.05)
        self.assertEqual(len(self.recorders['/encoders'].latest().data), 2)
        self.assertEqual(self.recorders['/sim/person'].latest().header.frame_id, 'world')

    def test_tf(self):
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        timeout = rospy.Duration(5.0)
        laser = buf.lookup_transform('base_link', self.laser_frame, rospy.Time(0), timeout)
        self.assertAlmostEqual(laser.transform.translation.x, -0.1016, places=4)
        self.assertAlmostEqual(laser.transform.translation.z, 0.0889, places=4)
        self.assertAlmostEqual(abs(laser.transform.rotation.z), 1.0, places=4)   # yaw pi
        start = buf.lookup_transform('world', 'odom', rospy.Time(0), timeout)
        self.assertAlmostEqual(start.transform.translation.x, -1.5, places=4)   # person world
        buf.lookup_transform('odom', self.child_frame, rospy.Time(0), timeout)
        buf.lookup_transform('odom', 'base_link', rospy.Time(0), timeout)


if __name__ == '__main__':
    rostest.rosrun('warmup_project', 'sim_topics', TestTopics)
