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

  <!-- Every key is a rosdep key; tools/install_deps.sh maps each to its Debian package
       (a ROS package foo_bar is python3-foo-bar, python3-* and the few in its table as named). -->
  <buildtool_depend>catkin</buildtool_depend>

  <!-- imported by the nodes and tools (src/, scripts/); <depend> because CMakeLists.txt
       passes them on as CATKIN_DEPENDS (a build_export_depend and an exec_depend) -->
  <depend>rospy</depend>
  <depend>rosbag</depend>
  <depend>genpy</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <!-- smach comes from PyPI's standalone-smach (tools/install_deps.sh): Debian has none -->
  <exec_depend>smach</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- started by the launch files -->
  <exec_depend>roslaunch</exec_depend>
  <!-- world.py finds the package's worlds/ through it when installed -->
  <exec_depend>rospkg</exec_depend>
  <exec_depend>rviz</exec_depend>

  <!-- the test tiers: rostest, and the unit tier's pytest -->
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <!-- tf.transformations: geometry's closed-form quaternions are held to its values -->
  <test_depend>tf</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
