# SPDX-License-Identifier: GPL-3.0-or-later
# AprilTag detection and pose with a guard against lost tags and pose flips: serves real cameras and the rendered one.
# Standalone or inside a ViSP source tree as a contrib module (see modules/sovs/CMakeLists.txt). Its tests measure the
# pose on images of the rendered camera, hence their dependency on vision_sim.
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/sovsContribModule.cmake)
  vp_add_module(tag_pose visp_core visp_vision visp_detection)
  vp_glob_module_sources()
  vp_module_include_directories()
  vp_create_module()
  sovs_contrib_add_tests(DEPENDS_ON visp_vision_sim)
  return()
endif()

file(GLOB TAG_POSE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(tag_pose SOURCES ${TAG_POSE_SOURCES} DEPENDS visp_core visp_vision visp_detection)
if(BUILD_VISION_SIM)
  sovs_add_module_tests(tag_pose LIBS visp_tag_pose visp_vision_sim)
endif()
