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
  <!-- The simulator: the dataset renders in it, the live demo runs it. -->
  <depend>en_sim</depend>
  <!-- The experiments of perception (training, evaluation, figure 7.4 (c), the benchmark)
       and symbol_perception in the launch files. -->
  <exec_depend>rs_symbol_grounding</exec_depend>
  <!-- The speech round trip of the report. -->
  <exec_depend>rs_speech</exec_depend>
  <exec_depend>en_nav</exec_depend>
  <!-- The dataset world and the replay (dataset_world, replay_perception.launch). -->
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <!-- Its behaviours as actions: move_base's for the task, Recovery goals for the rest. -->
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <!-- The live demo's measurement runs arena.launch. -->
  <exec_depend>roslaunch</exec_depend>
  <!-- The dataset: rosbags of encoded images and tf, rendered in pybullet. -->
  <exec_depend>rosbag</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <!-- The experiments and the report. -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <!-- Sweeps and the dataset renderer on a Dask cluster (rs_exp.cluster). -->
  <exec_depend>python3-dask</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
