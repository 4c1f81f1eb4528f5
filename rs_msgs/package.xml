<?xml version="1.0"?>
<package format="2">
  <name>rs_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the self-recovery stack: concepts, symbolic representations, failure events, recovery decisions, experience; and beside them the one conversion between them and the stack's Python types (rs_msgs.concepts, rs_msgs.camera) and a node's start (rs_msgs.node).</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- The conversions and the node start beside the messages (src/rs_msgs). -->
  <exec_depend>rs_util</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
