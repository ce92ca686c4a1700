# SPDX-License-Identifier: GPL-3.0-or-later
# check_no_shell.cmake on a tree made here: it must fail on the calls, naming their file and line, and let the
# longer names that end the same way pass. Usage: cmake -DWORK_DIR=<scratch dir> -DCHECK=<check_no_shell.cmake> -P
file(REMOVE_RECURSE ${WORK_DIR})
file(WRITE ${WORK_DIR}/apps/calls.cpp
     "throw std::system_error(errno, std::generic_category());\n"
     "if (std::system(command.c_str()) != 0)\n"
     "auto fs = filesystem(\"x\"); my_popen(\"y\");\n"
     "FILE *p = popen (\"ls\", \"r\");\n")
file(WRITE ${WORK_DIR}/tutorial/clean.h "int subsystem(int);\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK_DIR} -P ${CHECK} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "check_no_shell.cmake passed a tree that calls system() and popen():\n${out}${err}")
endif()
foreach(expected "apps/calls.cpp:2: if (std::system(command.c_str()) != 0)" "apps/calls.cpp:4: FILE *p = popen (")
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the message does not name '${expected}':\n${err}")
  endif()
endforeach()
foreach(passed "apps/calls.cpp:1:" "apps/calls.cpp:3:" "tutorial/clean.h")
  string(FIND "${err}" "${passed}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "'${passed}' was taken for a call:\n${err}")
  endif()
endforeach()
message(STATUS "check_no_shell.cmake names the two calls and passes the three longer names")
