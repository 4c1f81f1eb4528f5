<?xml version="1.0"?>
<package format="2">
  <name>en_nav</name>
  <version>0.1.0</version>
  <description>RITA's navigation in a mapped environment (thesis appendix B): a move_base_msgs/MoveBaseAction server that drives the robot to a pose with cmd_vel on its odometry, stops in front of what its laser sees in the way and aborts the goal when the way stays blocked. The controller and the blocked rule are plain Python; the move_base node is a thin wrapper.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rs_util</depend>
  <exec_depend>rs_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
