cmake_minimum_required(VERSION 3.0.2)
project(en_sim)

find_package(catkin REQUIRED COMPONENTS rospy std_msgs rs_msgs rs_util)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS rospy std_msgs rs_msgs)

# RITA in the pybullet arena (pybullet: the build's Python).
rs_util_install_python(PROGRAMS nodes/rita_sim DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
