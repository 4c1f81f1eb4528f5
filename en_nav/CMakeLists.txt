cmake_minimum_required(VERSION 3.0.2)
project(en_nav)

find_package(catkin REQUIRED COMPONENTS rs_util)
catkin_python_setup()
catkin_package()

# The move_base action server over cmd_vel.
rs_util_install_python(PROGRAMS nodes/move_base DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
