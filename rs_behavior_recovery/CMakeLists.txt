cmake_minimum_required(VERSION 3.0.2)
project(rs_behavior_recovery)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
