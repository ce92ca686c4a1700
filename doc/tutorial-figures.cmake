# SPDX-License-Identifier: GPL-3.0-or-later
# Runs each tutorial with --out OUT and draws the figures of the tutorial pages from the CSV files they write.
file(MAKE_DIRECTORY ${OUT})
foreach(t ${TUTORIALS})
  execute_process(COMMAND ${t} --out ${OUT} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${t} failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND gnuplot ${PLOT} WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gnuplot failed on ${PLOT} (${rc})")
endif()
# Tutorial 5 draws its own pictures; its page shows the one at t = 2 s.
file(COPY_FILE ${OUT}/tutorial-05-050.png ${OUT}/tutorial-05.png)
