cmake_minimum_required(VERSION 3.0.2)
project(en_description)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
