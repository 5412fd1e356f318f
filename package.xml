<?xml version="1.0"?>
<package format="3">
  <name>cae_explore</name>
  <version>0.3.0</version>
  <description>
    Cluster Autonomous Exploration (CAE): mapless goal-directed exploration for a
    differential-drive robot with a 2D laser and odometry, with its own fast 2D simulator.
  </description>
  <maintainer email="maintainers@cae-explore.dev">cae_explore developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_depend>python3-catkin-pkg</build_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>python3-sklearn</test_depend>  <!-- the tests compare our DBSCAN with it -->
  <test_depend>rostopic</test_depend>
</package>
