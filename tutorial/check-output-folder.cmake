# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the tutorial EXE with ARGS (a list) from an empty working directory WORK and checks its exit status (STATUS),
# that its output contains EXPECT and that it wrote nothing into the working directory.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${EXE} ${ARGS} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc STREQUAL "${STATUS}")
  message(FATAL_ERROR "exit status '${rc}', expected ${STATUS}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${out}${err}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the output does not contain '${EXPECT}':\nstdout: ${out}\nstderr: ${err}")
endif()
file(GLOB written ${WORK}/*)
if(written)
  message(FATAL_ERROR "the tutorial wrote into its working directory: ${written}")
endif()
