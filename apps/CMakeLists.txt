# SPDX-License-Identifier: GPL-3.0-or-later
# sovs_add_refusal_test(<name> <target> <expected message> [NO_FILE <path>] <arguments>...): the program refuses the
# arguments with exit status 1 and an error message that contains the expected text, and creates no <path>.
set(SOVS_CHECK_REFUSED ${CMAKE_CURRENT_SOURCE_DIR}/check_refused.cmake)
function(sovs_add_refusal_test name target expected)
  cmake_parse_arguments(R "" "NO_FILE" "" ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${target}> "-DARGS=${R_UNPARSED_ARGUMENTS}"
                                "-DEXPECT=${expected}" "-DNO_FILE=${R_NO_FILE}" -P ${SOVS_CHECK_REFUSED})
  set_tests_properties(${name} PROPERTIES LABELS app)
endfunction()

# Every program that starts another (gnuplot, ffmpeg), and the tests that do, start it through this one helper.
add_library(sovs-child-process STATIC childProcess.cpp)
target_include_directories(sovs-child-process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sovs-child-process PUBLIC visp_core)
if(BUILD_TESTS)
  # Real children: exit statuses, a time limit, stdin through a pipe, a child that never reads, a missing program,
  # an argument passed literally.
  sovs_add_gtest(testChildProcess testChildProcess.cpp LIBS sovs-child-process LABELS app)
  target_compile_definitions(testChildProcess PRIVATE SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/child-process-test")
endif()

if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  add_subdirectory(sovs-experiments)
  add_subdirectory(servo-pbvs-apriltag)
endif()
