<?xml version="1.0"?>
<package format="2">
  <name>rs_speech</name>
  <version>0.1.0</version>
  <description>The robot's voice and ears (thesis 3.4): espeak-ng synthesis, pocketsphinx recognition with a grammar made from the ontology, and the speak and listen nodes.</description>
  <maintainer email="dev@rs-stack.invalid">rs_stack developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rs_util</depend>
  <depend>rs_behavior_recovery</depend>
  <exec_depend>rs_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>espeak-ng</exec_depend>
  <exec_depend>alsa-utils</exec_depend>
  <exec_depend>python3-pocketsphinx-pip</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
