# SPDX-License-Identifier: GPL-3.0-or-later
# The sovs core: features, second-order task, first-order baselines, joint mapping and computed torque.
# Standalone (the top-level CMakeLists.txt, against an installed ViSP) or inside a ViSP source tree as a contrib
# module (VISP_CONTRIB_MODULES_PATH=<sovs>/modules); the headers and include paths are the same in both.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsDefineModule.cmake)
sovs_define_module(sovs VISP visp_core visp_visual_features visp_vs LINK Eigen3::Eigen TESTS_NEED visp_robot)
