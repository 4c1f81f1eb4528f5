cmake_minimum_required(VERSION 3.0.2)
project(rs_symbol_grounding)

# The PCL core is a plain library; catkin only builds it, and the Python module over it.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(catkin REQUIRED COMPONENTS rs_util)
find_package(PCL 1.10 REQUIRED COMPONENTS common features io search kdtree segmentation sample_consensus)
find_package(pybind11 CONFIG REQUIRED)

catkin_python_setup()
catkin_package(INCLUDE_DIRS include LIBRARIES rs_symbol_grounding_core)

# The core: knows nothing of ROS or Python (KISS-ICP's shape, STYLE "Layers").
add_library(rs_symbol_grounding_core
  src/core/cloud.cpp
  src/core/segmentation.cpp
  src/core/grid_growing.cpp
  src/core/features.cpp
  src/core/mlesac.cpp
  src/core/object_stage.cpp
  src/core/labelled_pcd.cpp
  src/core/perception.cpp
  src/core/validation.cpp)
target_include_directories(rs_symbol_grounding_core PUBLIC include ${PCL_INCLUDE_DIRS})
target_link_libraries(rs_symbol_grounding_core PUBLIC ${PCL_LIBRARIES})
target_compile_definitions(rs_symbol_grounding_core PUBLIC ${PCL_DEFINITIONS})

# The one binding file, put beside the Python package of the devel space.
pybind11_add_module(_core src/bindings.cpp)
target_link_libraries(_core PRIVATE rs_symbol_grounding_core)
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

install(TARGETS rs_symbol_grounding_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS _core LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
rs_util_install_python(PROGRAMS nodes/symbol_perception DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core test/test_core.cpp)
  if(TARGET test_core)
    target_link_libraries(test_core rs_symbol_grounding_core)
  endif()
  catkin_add_gtest(test_mlesac test/test_mlesac.cpp)
  if(TARGET test_mlesac)
    target_link_libraries(test_mlesac rs_symbol_grounding_core)
  endif()
  catkin_add_gtest(test_validation test/test_validation.cpp)
  if(TARGET test_validation)
    target_link_libraries(test_validation rs_symbol_grounding_core)
  endif()
endif()
