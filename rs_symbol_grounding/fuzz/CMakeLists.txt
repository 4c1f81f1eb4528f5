# libFuzzer targets of the perception core, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer outside catkin's Release build: tools/fuzz.sh configures this
# directory into build/fuzz. Every source of the core is compiled again here with the
# sanitizers; PCL's own libraries are linked as Debian built them (uninstrumented: a wild
# access inside them is found as a crash, not as a sanitizer report). RS_FUZZ_PCL_TEMPLATES=ON
# instantiates PCL's templates in the core (PCL_NO_PRECOMPILE) so that the sanitizers see inside
# the integral images, searches and model fits too, at many times the build time.
cmake_minimum_required(VERSION 3.13)
project(rs_symbol_grounding_fuzz C CXX)  # C: PCL's VTK looks for MPI's C part

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

find_package(PCL 1.10 REQUIRED COMPONENTS common features io search kdtree segmentation sample_consensus)

set(SANITIZERS address,undefined)
# The core under test: this checkout's, or another's (-DRS_FUZZ_CORE=<its rs_symbol_grounding>).
set(RS_FUZZ_CORE ${CMAKE_CURRENT_SOURCE_DIR}/.. CACHE PATH "the rs_symbol_grounding folder to fuzz")
set(CORE ${RS_FUZZ_CORE})
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CORE}/src/core/*.cpp)

add_library(core_fuzz STATIC ${CORE_SOURCES})
target_include_directories(core_fuzz PUBLIC ${CORE}/include ${PCL_INCLUDE_DIRS})
target_link_libraries(core_fuzz PUBLIC ${PCL_LIBRARIES})
target_compile_definitions(core_fuzz PUBLIC ${PCL_DEFINITIONS})
option(RS_FUZZ_PCL_TEMPLATES "instantiate PCL's templates in the core, under the sanitizers" OFF)
if(RS_FUZZ_PCL_TEMPLATES)
  target_compile_definitions(core_fuzz PUBLIC PCL_NO_PRECOMPILE)
endif()
# Undefined behaviour ends the run as a finding, as a memory error does.
target_compile_options(core_fuzz PUBLIC -O1 -g -fno-omit-frame-pointer
  -fsanitize=fuzzer-no-link,${SANITIZERS} -fno-sanitize-recover=undefined)
target_link_options(core_fuzz PUBLIC -fsanitize=${SANITIZERS})

foreach(target fuzz_perceive fuzz_segmentation fuzz_features fuzz_labelled_pcd)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE core_fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
