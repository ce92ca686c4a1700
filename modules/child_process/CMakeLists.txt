# SPDX-License-Identifier: GPL-3.0-or-later
# sovs::ChildProcess: every program that starts another (gnuplot, ffmpeg), and the tests that do, start it through this
# one helper, without a shell and with time limits. A static library of the standalone build, used by the programs,
# the tests and the video encoder of arm_render; the contrib build has no program to start.
if(COMMAND vp_add_module)
  return()
endif()
add_library(sovs-child-process STATIC childProcess.cpp)
target_include_directories(sovs-child-process PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(sovs-child-process PUBLIC visp_core)
# A static visp_arm_render links it into its users: then it is installed and exported with it.
if(NOT BUILD_SHARED_LIBS)
  install(TARGETS sovs-child-process EXPORT sovsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
if(BUILD_TESTS)
  # Real children: exit statuses, a time limit, stdin through a pipe, a child that never reads, a missing program,
  # an argument passed literally.
  sovs_add_gtest(testChildProcess test/testChildProcess.cpp LIBS sovs-child-process LABELS app)
  target_compile_definitions(testChildProcess PRIVATE SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/child-process-test")
endif()
