# SPDX-License-Identifier: GPL-3.0-or-later
# Fails, naming the file and the line, when a C or C++ source of modules, apps, test or tutorial calls system() or
# popen(), which start a program through a shell. Programs are started by sovs::ChildProcess
# (modules/child_process/childProcess.h).
# Usage: cmake -DROOT=<source dir> -P check_no_shell.cmake
file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/modules/* ${ROOT}/apps/* ${ROOT}/test/* ${ROOT}/tutorial/*)
set(found "")
set(n 0)
foreach(f ${files})
  if(NOT f MATCHES "\\.(c|cc|cpp|cxx|h|hh|hpp)$" OR f MATCHES "^test/fuzz/(corpus|regressions)/"
     OR f MATCHES "^test/downstream-check/")
    continue()
  endif()
  math(EXPR n "${n} + 1")
  file(STRINGS ${ROOT}/${f} lines)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    # A call, not a longer name that ends the same way (std::system_error, filesystem(...), my_popen()).
    if(line MATCHES "(^|[^A-Za-z0-9_])(system|popen)[ \t]*\\(")
      string(STRIP "${line}" text)
      list(APPEND found "${f}:${line_number}: ${text}")
    endif()
  endforeach()
endforeach()
if(found)
  string(REPLACE ";" "\n  " found "${found}")
  message(FATAL_ERROR "a program started through a shell (use sovs::ChildProcess):\n  ${found}")
endif()
message(STATUS "no system() or popen() in ${n} sources")
