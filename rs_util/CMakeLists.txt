cmake_minimum_required(VERSION 3.0.2)
project(rs_util)

find_package(catkin REQUIRED)
catkin_python_setup()
# rs_util_install_python for the packages' nodes and scripts (cmake/rs_util-extras.cmake).
catkin_package(CFG_EXTRAS rs_util-extras.cmake)
