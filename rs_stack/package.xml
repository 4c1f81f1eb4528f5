<?xml version="1.0"?>
<package format="2">
  <name>rs_stack</name>
  <version>0.1.0</version>
  <description>Metapackage of the self-recovery stack: a domestic service robot that learns to recover from failures nobody programmed it for.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rs_msgs</exec_depend>
  <exec_depend>rs_util</exec_depend>
  <exec_depend>rs_behavior_recovery</exec_depend>
  <exec_depend>en_behavior</exec_depend>
  <exec_depend>rs_exp</exec_depend>
  <exec_depend>rs_symbol_grounding</exec_depend>
  <exec_depend>rs_speech</exec_depend>
  <exec_depend>en_nav</exec_depend>
  <exec_depend>en_description</exec_depend>
  <exec_depend>en_sim</exec_depend>
  <export><metapackage/></export>
</package>
