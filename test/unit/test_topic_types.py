"""A topic read with one type and published with another is found (controllers/io.py): rospy
refuses the connection and says so only in its log, so the nodes log it as an error."""
from warmup_project.controllers.io import TYPE_HINTS, mismatched_types


def test_a_bump_published_as_the_2017_drivers_type_is_a_mismatch_with_a_hint():
    ours = {'/bump': 'std_msgs/Int8MultiArray', '/scan': 'sensor_msgs/LaserScan'}
    published = [('/bump', 'neato_node/Bump'), ('/scan', 'sensor_msgs/LaserScan'),
                 ('/odom', 'nav_msgs/Odometry')]
    assert mismatched_types(ours, published) == [
        ('/bump', 'std_msgs/Int8MultiArray', 'neato_node/Bump')]
    assert 'bump_2017:=true' in TYPE_HINTS['neato_node/Bump']


def test_matching_or_unpublished_topics_are_no_mismatch():
    ours = {'/bump': 'std_msgs/Int8MultiArray'}
    assert mismatched_types(ours, [('/bump', 'std_msgs/Int8MultiArray')]) == []
    assert mismatched_types(ours, []) == []
