# SPDX-License-Identifier: GPL-3.0-or-later
# The documentation (target "doc"): Doxygen over the public headers, the main page and one page per tutorial, with
# the figures the tutorials make, and the pages of doc/*.md. Any Doxygen warning fails the target. The pages load
# Debian's MathJax (libjs-mathjax), linked into the html folder, so that the formulas are typeset offline.
find_path(SOVS_MATHJAX_DIR MathJax.js PATHS /usr/share/javascript/mathjax NO_DEFAULT_PATH
          DOC "MathJax 2 folder (Debian: libjs-mathjax)")
if(NOT SOVS_MATHJAX_DIR)
  message(STATUS "sovs: no doc target (needs MathJax 2: apt-get install libjs-mathjax)")
  return()
endif()
set(SOVS_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(SOVS_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
set(SOVS_DOC_IMAGES ${CMAKE_CURRENT_BINARY_DIR}/images)
set(SOVS_DOC_MODULE_INPUTS "")
foreach(module sovs tag_pose robot_mujoco arm_render vision_sim study)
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
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${SOVS_MATHJAX_DIR} ${SOVS_DOC_OUTPUT}/html/mathjax
  COMMAND ${CMAKE_COMMAND} -DLOG=${SOVS_DOC_OUTPUT}/warnings.log -P ${CMAKE_CURRENT_SOURCE_DIR}/check-warnings.cmake
  DEPENDS ${tutorials}
  COMMENT "Doxygen documentation in ${SOVS_DOC_OUTPUT}/html"
  VERBATIM)

# Opens the main page and a class page in headless Chromium and checks that MathJax typeset every formula. It reads
# the pages the doc target built (scripts/build-doc runs it after the build) and is skipped when there are none.
if(BUILD_TESTS)
  find_program(SOVS_CHROMIUM chromium DOC "Chromium, for the test of the documentation's formulas")
  add_test(NAME doc-mathjax
           COMMAND ${CMAKE_COMMAND} -DHTML=${SOVS_DOC_OUTPUT}/html -DCHROMIUM=${SOVS_CHROMIUM}
                   "-DPAGES=index.html;classvpServoSecondOrder.html" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mathjax-check
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check-mathjax.cmake)
  set_tests_properties(doc-mathjax PROPERTIES LABELS doc SKIP_REGULAR_EXPRESSION "doc-mathjax: skipped" TIMEOUT 400)
endif()
