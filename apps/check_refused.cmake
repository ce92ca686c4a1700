# SPDX-License-Identifier: GPL-3.0-or-later
# Runs EXE with ARGS (a list) and checks that it refuses them: exit status 1, not a crash, and an error message
# that contains EXPECT (typically the option and its bad value). With NO_FILE, that path must not exist afterwards:
# the program refused before creating anything.
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "exit status '${rc}', expected 1\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the error message does not contain '${EXPECT}':\n${err}")
endif()
if(NO_FILE AND EXISTS "${NO_FILE}")
  message(FATAL_ERROR "'${NO_FILE}' was created although the arguments were refused")
endif()
