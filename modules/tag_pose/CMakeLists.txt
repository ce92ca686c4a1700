# SPDX-License-Identifier: GPL-3.0-or-later
# AprilTag detection and pose with a guard against lost tags and pose flips: serves real cameras and the rendered one.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt). Its tests measure the
# pose on images of the rendered camera, hence their dependency on vision_sim.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsDefineModule.cmake)
sovs_define_module(tag_pose VISP visp_core visp_vision visp_detection TESTS_NEED visp_vision_sim)
