# SPDX-License-Identifier: GPL-3.0-or-later
# The MuJoCo-backed arm: the controller's model of a serial arm, the simulated plant and the arm's description.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt), which is left out
# when MuJoCo is not found.
if(COMMAND vp_add_module)
  find_package(mujoco QUIET)
  if(NOT mujoco_FOUND)
    message(STATUS "sovs: MuJoCo not found, the robot_mujoco module is not built")
    return()
  endif()
else()
  find_package(mujoco REQUIRED)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsDefineModule.cmake)
sovs_define_module(robot_mujoco VISP visp_sovs visp_core visp_robot LINK mujoco::mujoco Eigen3::Eigen USES_DATA)
