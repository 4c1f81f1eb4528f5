<?xml version="1.0"?>
<package format="2">
  <name>en_description</name>
  <version>0.1.0</version>
  <description>RITA's robot description: the URDF of the robot (base, lift, arm, the top and lower RGBD cameras, the laser) and the models of the objects of the test scenarios (box, ball, person). Data only.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>
