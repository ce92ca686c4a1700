# SPDX-License-Identifier: GPL-3.0-or-later
# The numbered tutorials, from the free-flying camera to the torque-controlled arm. Each runs headless under ctest
# and exits with failure when its servo does not converge.
file(GLOB SOVS_TUTORIALS CONFIGURE_DEPENDS tutorial-*.cpp)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check-output-folder.cmake)
foreach(src ${SOVS_TUTORIALS})
  get_filename_component(name ${src} NAME_WE)
  if((name MATCHES "gen3" AND NOT BUILD_ROBOT_MUJOCO) OR (name MATCHES "apriltag" AND NOT BUILD_VISION_SIM)
     OR (name MATCHES "render" AND NOT SOVS_HAVE_ARM_RENDERER))
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE visp_sovs visp_robot)
  if(name MATCHES "gen3")
    target_link_libraries(${name} PRIVATE visp_robot_mujoco)
  endif()
  if(name MATCHES "apriltag")
    target_link_libraries(${name} PRIVATE visp_tag_pose visp_vision_sim)
  endif()
  if(name MATCHES "render")
    target_link_libraries(${name} PRIVATE visp_arm_render visp_io)
  endif()
  target_compile_definitions(${name} PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
  if(BUILD_TESTS)
    # Each tutorial writes into the folder it is given, and nothing into its working directory.
    set(out ${CMAKE_CURRENT_BINARY_DIR}/out/${name})
    file(MAKE_DIRECTORY ${out})
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${name}> "-DARGS=--out;${out}" -DSTATUS=0
                                  -DEXPECT=${out}/ -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -P ${check})
    set_tests_properties(${name} PROPERTIES LABELS tutorial)
  endif()
endforeach()

# The folder option, on tutorial 1 (they share tutorialOutput.h): a fresh temporary folder by default, refusals that
# name the bad argument.
if(BUILD_TESTS)
  set(tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
  file(MAKE_DIRECTORY ${tmp})
  set(t01 tutorial-01-so-pbvs-camera)
  function(tutorial_folder_test case status expect) # ARGN: the arguments
    add_test(NAME ${t01}-${case} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${t01}> "-DARGS=${ARGN}" -DSTATUS=${status}
                                          "-DEXPECT=${expect}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${t01}-${case} -P ${check})
    set_tests_properties(${t01}-${case} PROPERTIES LABELS tutorial ENVIRONMENT TMPDIR=${tmp})
  endfunction()
  tutorial_folder_test(default-folder 0 "${tmp}/tutorial-01-")
  tutorial_folder_test(refuses-missing-folder 1 "--out '${tmp}/missing' is not a writable folder" --out ${tmp}/missing)
  tutorial_folder_test(refuses-argument 1 "unexpected argument '--output'" --output ${tmp})
  tutorial_folder_test(refuses-out-without-folder 1 "unexpected argument '--out'" --out)
  # A write that fails (the CSV file a link to /dev/full) is an error, not a silent success.
  file(MAKE_DIRECTORY ${tmp}/full)
  file(CREATE_LINK /dev/full ${tmp}/full/tutorial-01.csv SYMBOLIC)
  tutorial_folder_test(full-disk 1 "tutorial-01: cannot write ${tmp}/full/tutorial-01.csv" --out ${tmp}/full)
endif()
