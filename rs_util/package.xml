<?xml version="1.0"?>
<package format="2">
  <name>rs_util</name>
  <version>0.1.0</version>
  <description>Shared utilities of the self-recovery stack: typed configuration loading, statistics, seeding. Imports no rospy.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
