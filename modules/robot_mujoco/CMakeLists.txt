# SPDX-License-Identifier: GPL-3.0-or-later
# The MuJoCo-backed arm: the controller's model of a serial arm and the simulated plant.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt).
if(COMMAND vp_add_module)
  find_package(mujoco QUIET)
  if(NOT mujoco_FOUND)
    message(STATUS "sovs: MuJoCo not found, the robot_mujoco module is not built")
    return()
  endif()
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsContribModule.cmake)
  vp_add_module(robot_mujoco visp_sovs visp_core visp_robot)
  file(GLOB_RECURSE sources "${CMAKE_CURRENT_LIST_DIR}/src/*.cpp" "${CMAKE_CURRENT_LIST_DIR}/src/*.h")
  file(GLOB headers "${CMAKE_CURRENT_LIST_DIR}/include/visp3/robot_mujoco/*.h")
  vp_set_module_sources(HEADERS ${headers} SOURCES ${sources})
  vp_module_include_directories(${EIGEN3_INCLUDE_DIR})
  vp_create_module(mujoco::mujoco)
  # sovs::dataPath()'s default.
  target_compile_definitions(visp_robot_mujoco PRIVATE SOVS_DATA_DIR="${SOVS_CONTRIB_DATA_DIR}")
  sovs_contrib_add_tests()
  return()
endif()

find_package(mujoco REQUIRED)

file(GLOB_RECURSE ROBOT_MUJOCO_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(robot_mujoco SOURCES ${ROBOT_MUJOCO_SOURCES} DEPENDS visp_sovs visp_core visp_robot mujoco::mujoco
                                                                    Eigen3::Eigen)
# sovs::dataPath()'s default.
target_compile_definitions(visp_robot_mujoco PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
sovs_add_module_tests(robot_mujoco LIBS visp_robot_mujoco)
sovs_add_module_benchmarks(LIBS visp_robot_mujoco)
