cmake_minimum_required(VERSION 3.0.2)
project(rs_exp)

find_package(catkin REQUIRED COMPONENTS rospy std_msgs rs_msgs rs_util)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS rospy std_msgs rs_msgs)

# Node scripts are listed here as they are added.
set(NODES)
# Experiment executables (ROS-free, run with rosrun or directly).
list(APPEND NODES scripts/run_experiment scripts/reproduce)
# Sweeps over a grid of methods, parameters, scenarios and seeds, on Dask (docs/sweeps.md).
list(APPEND NODES scripts/sweep)
# Random-rule scenario files and the benchmark of every method on them.
list(APPEND NODES scripts/random_rules scripts/rule_benchmark)
# The dataset generator: it renders with pybullet, so it runs with the build's Python.
list(APPEND NODES scripts/generate_dataset scripts/situation_features)
# The perception benchmark: renders its samples when there is no dataset.
list(APPEND NODES scripts/benchmark_perception)
# The object stage scored on public labelled Kinect recordings (mOSD), when present.
list(APPEND NODES scripts/real_depth_perception)
# A camera's bag of those recordings, and teaching perception on them.
list(APPEND NODES scripts/camera_bag scripts/teach_perception)
# Figure 7.4's frames of a dataset situation (pybullet: the build's Python).
list(APPEND NODES nodes/save_frames)
# The dataset world: scenario failures replayed from the dataset bags (docs/dataset.md).
list(APPEND NODES nodes/dataset_world)
rs_util_install_python(PROGRAMS ${NODES} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# What the code finds through rs_util.files: launch files, rewards, scenarios and sweeps.
install(DIRECTORY launch config scenarios sweeps DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
