<?xml version="1.0"?>
<package format="2">
  <name>rs_symbol_grounding</name>
  <version>0.1.0</version>
  <description>Symbol perception (thesis chapter 7): a PCL core that segments RGBD frames into surfaces with 28 features each, its pybind11 module, and concept templates learned with scikit-learn.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>eigen</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <!-- The core links PCL's libraries: needed to build and to run. -->
  <depend>libpcl-all-dev</depend>
  <depend>rs_util</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rs_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>geometry_msgs</test_depend>
</package>
