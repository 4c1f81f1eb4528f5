cmake_minimum_required(VERSION 3.0.2)
project(rs_speech)

find_package(catkin REQUIRED COMPONENTS rs_util)
catkin_python_setup()
catkin_package()

# The speak and listen nodes, and the round trip of voice and ears (ROS-free).
rs_util_install_python(PROGRAMS nodes/speak nodes/listen scripts/speech_round_trip
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
