<?xml version="1.0"?>
<package format="2">
  <name>rs_behavior_recovery</name>
  <version>0.1.0</version>
  <description>Recoverers and exploration schemes (Naive, epsilon-greedy, Interval Estimation): a ROS-independent Python library that learns which recovery solution fits a failure.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rs_util</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- The peer recoverer peer/vw: Vowpal Wabbit's contextual bandit, from pip. -->
  <exec_depend>python3-vowpalwabbit-pip</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
