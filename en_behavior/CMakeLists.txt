cmake_minimum_required(VERSION 3.0.2)
project(en_behavior)

find_package(catkin REQUIRED COMPONENTS rospy std_msgs rs_msgs rs_util)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS rospy std_msgs rs_msgs)

rs_util_install_python(PROGRAMS nodes/brain nodes/recovery_layer scripts/experience
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The experience store finds its Alembic migrations beside the package.
install(DIRECTORY migrations DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
