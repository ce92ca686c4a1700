# SPDX-License-Identifier: GPL-3.0-or-later
# The sovs core: features, second-order task, first-order baselines, joint mapping and computed torque.
# Standalone (the top-level CMakeLists.txt, against an installed ViSP) or inside a ViSP source tree as a contrib
# module (VISP_CONTRIB_MODULES_PATH=<sovs>/modules); the headers and include paths are the same in both.
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsContribModule.cmake)
  vp_add_module(sovs visp_core visp_visual_features visp_vs)
  vp_glob_module_sources()
  vp_module_include_directories(${EIGEN3_INCLUDE_DIR})
  vp_create_module()
  sovs_contrib_add_tests(DEPENDS_ON visp_robot)
  return()
endif()

file(GLOB_RECURSE SOVS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(sovs SOURCES ${SOVS_SOURCES} DEPENDS visp_core visp_visual_features visp_vs Eigen3::Eigen)
sovs_add_module_tests(sovs LIBS visp_sovs visp_robot)
sovs_add_module_benchmarks(LIBS visp_sovs)
