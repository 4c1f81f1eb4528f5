<?xml version="1.0"?>
<package format="2">
  <name>rs_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the self-recovery stack: concepts, symbolic representations, failure events, recovery decisions, experience.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
