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

if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  add_subdirectory(sovs-experiments)
  add_subdirectory(servo-pbvs-apriltag)
endif()
