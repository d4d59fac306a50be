<?xml version="1.0"?>
<package format="2">
  <name>tillage_sim</name>
  <version>0.1.0</version>
  <description>
    Discrete-element simulation of tractor-mounted tillage implements working soil:
    a ROS-free DEM core, hitch kinematics, implement descriptions, performance metrics
    and design-of-experiments tools, with thin ROS 1 nodes around them.
  </description>
  <maintainer email="tillage-sim@example.org">tillage_sim developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json</depend>

  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rosbag</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
