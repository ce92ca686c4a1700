# SPDX-License-Identifier: GPL-3.0-or-later
# The rendered AprilTag camera: the images a wrist camera would deliver of a tag36h11 marker.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt). Its tests check the
# rendered corners against those the tag pose estimator detects; the closed-loop benchmark also runs the control law
# and the simulated arm.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsDefineModule.cmake)
if(BUILD_ROBOT_MUJOCO)
  sovs_define_module(vision_sim VISP visp_core visp_robot visp_io TESTS_NEED visp_tag_pose visp_detection
                     BENCHMARKS_NEED visp_tag_pose visp_sovs visp_robot_mujoco)
else()
  sovs_define_module(vision_sim VISP visp_core visp_robot visp_io TESTS_NEED visp_tag_pose visp_detection
                     BENCHMARKS_NEED visp_tag_pose BENCHMARKS_EXCLUDE "benchmarkVisionLoop")
endif()
