<?xml version="1.0"?>
<package format="3">
  <name>warmup_project</name>
  <version>0.1.0</version>
  <description>
    The CompRobo Neato warmup project: drive a square, wall following, person following,
    obstacle avoidance, teleop and a SMACH state machine, with a pure-Python Neato simulator
    that speaks the real robot's interface, a scorer that judges behaviours by ground truth,
    and tools to replay real recordings.
  </description>
  <maintainer email="dev@warmup.local">warmup_project developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rospy</build_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>smach</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
