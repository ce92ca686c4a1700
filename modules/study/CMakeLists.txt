# SPDX-License-Identifier: GPL-3.0-or-later
# The study of the paper as a library: the scenario registry, the run specification and options, the torque and
# vision runs, their recorder and metrics, the scheduler, the shards and their merge, and a run's time series read
# back. sovs-experiments adds the command line's main, the report and the figures.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt).
find_package(Threads REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsDefineModule.cmake)
sovs_define_module(study VISP visp_sovs visp_robot_mujoco visp_tag_pose visp_vision_sim visp_core visp_vs visp_io
                   LINK Threads::Threads Eigen3::Eigen USES_DATA EXPORT_ALL)
