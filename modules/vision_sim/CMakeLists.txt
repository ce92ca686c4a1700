# SPDX-License-Identifier: GPL-3.0-or-later
# The rendered AprilTag camera: the images a wrist camera would deliver of a tag36h11 marker.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt).
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsContribModule.cmake)
  vp_add_module(vision_sim visp_core visp_robot visp_io)
  vp_glob_module_sources()
  vp_module_include_directories()
  vp_create_module()
  sovs_contrib_add_tests(DEPENDS_ON visp_tag_pose visp_detection)
  return()
endif()

file(GLOB VISION_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(vision_sim SOURCES ${VISION_SIM_SOURCES} DEPENDS visp_core visp_robot visp_io)

# The rendered corners are checked against those the tag pose estimator detects.
sovs_add_module_tests(vision_sim LIBS visp_vision_sim visp_tag_pose visp_detection)

if(BUILD_BENCHMARKS)
  file(GLOB VISION_SIM_BENCHMARKS CONFIGURE_DEPENDS benchmark/*.cpp)
  foreach(src ${VISION_SIM_BENCHMARKS})
    get_filename_component(name ${src} NAME_WE)
    if(name STREQUAL "benchmarkVisionLoop")
      # The closed loop also runs the control law and the simulated arm.
      if(BUILD_ROBOT_MUJOCO)
        sovs_add_benchmark(${name} ${src} LIBS visp_vision_sim visp_tag_pose visp_sovs visp_robot_mujoco)
      endif()
    else()
      sovs_add_benchmark(${name} ${src} LIBS visp_vision_sim visp_tag_pose)
    endif()
  endforeach()
endif()
