# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation (target "doc"): Doxygen over the public headers, the main page and one page per tutorial, with
# the figures the tutorials make. Any Doxygen warning fails the target.
set(SOVS_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(SOVS_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
set(SOVS_DOC_IMAGES ${CMAKE_CURRENT_BINARY_DIR}/images)
set(SOVS_DOC_MODULE_INPUTS "")
foreach(module sovs tag_pose robot_mujoco arm_render vision_sim)
  if(TARGET visp_${module})
    string(APPEND SOVS_DOC_MODULE_INPUTS
           " ${PROJECT_SOURCE_DIR}/modules/${module}/include ${PROJECT_SOURCE_DIR}/modules/${module}/src")
  endif()
endforeach()
configure_file(Doxyfile.in Doxyfile @ONLY)

set(tutorials tutorial-01-so-pbvs-camera tutorial-02-so-ibvs-camera tutorial-03-so-pbvs-gen3-torque
              tutorial-04-so-pbvs-apriltag-gen3-velocity tutorial-05-render-gen3-run)
set(tutorial_files "")
foreach(t ${tutorials})
  list(APPEND tutorial_files $<TARGET_FILE:${t}>)
endforeach()
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} "-DTUTORIALS=${tutorial_files}" -DOUT=${SOVS_DOC_IMAGES}
          -DPLOT=${CMAKE_CURRENT_SOURCE_DIR}/plot-tutorials.gp -P ${CMAKE_CURRENT_SOURCE_DIR}/tutorial-figures.cmake
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -DLOG=${SOVS_DOC_OUTPUT}/warnings.log -P ${CMAKE_CURRENT_SOURCE_DIR}/check-warnings.cmake
  DEPENDS ${tutorials}
  COMMENT "Doxygen documentation in ${SOVS_DOC_OUTPUT}/html"
  VERBATIM)
