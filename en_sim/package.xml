<?xml version="1.0"?>
<package format="2">
  <name>en_sim</name>
  <version>0.1.0</version>
  <description>RITA in simulation, in the role of the thesis's en_gazebo: the three-entrance arena, the robot, its RGBD cameras, laser and odometry in pybullet (ROS-free), and the rita_sim node that publishes its sensors and /clock, takes cmd_vel and carries out the brain's behaviours in the physics.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>rs_msgs</depend>
  <depend>rs_util</depend>
  <!-- The blocked rule's corridor distance, the same as the navigation's. -->
  <exec_depend>en_nav</exec_depend>
  <!-- The remote behaviours' states and the solutions the world carries out. -->
  <depend>en_behavior</depend>
  <depend>rs_behavior_recovery</depend>
  <!-- People who hear the robot's ask as sound (~recovery/speech). -->
  <exec_depend>rs_speech</exec_depend>
  <!-- RITA's URDF and the object models. -->
  <exec_depend>en_description</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
