# SPDX-License-Identifier: GPL-3.0-or-later
# The study of the paper as a library: the scenario registry, the run specification and options, the torque and
# vision runs, their recorder and metrics, the scheduler, the shards and their merge, and a run's time series read
# back. sovs-experiments adds the command line's main, the report and the figures.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt).
find_package(Threads REQUIRED)
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsContribModule.cmake)
  vp_add_module(study visp_sovs visp_robot_mujoco visp_tag_pose visp_vision_sim visp_core visp_vs visp_io)
  vp_glob_module_sources()
  vp_module_include_directories(${EIGEN3_INCLUDE_DIR})
  vp_create_module(Threads::Threads)
  target_compile_definitions(visp_study PRIVATE SOVS_DATA_DIR="${SOVS_CONTRIB_DATA_DIR}")
  sovs_contrib_add_tests()
  return()
endif()

file(GLOB STUDY_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(study SOURCES ${STUDY_SOURCES} DEPENDS visp_sovs visp_robot_mujoco visp_tag_pose visp_vision_sim
                                                       visp_core visp_vs visp_io Threads::Threads)
target_compile_definitions(visp_study PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
sovs_add_module_tests(study LIBS visp_study)
