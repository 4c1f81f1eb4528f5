cmake_minimum_required(VERSION 3.0.2)
project(rs_stack)
find_package(catkin REQUIRED)
catkin_metapackage()
