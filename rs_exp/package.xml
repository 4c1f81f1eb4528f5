<?xml version="1.0"?>
<package format="2">
  <name>rs_exp</name>
  <version>0.1.0</version>
  <description>Scenarios, simulated rewards, the experiment runner and the reproduction report of the thesis experiments.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>rs_msgs</depend>
  <depend>rs_util</depend>
  <depend>rs_behavior_recovery</depend>
  <depend>en_behavior</depend>
  <test_depend>rostest</test_depend>
</package>
