# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the build tree at SOVS_BINARY_DIR into a scratch prefix, then configures, builds and runs the downstream
# project in DOWNSTREAM_SOURCE_DIR against it.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${SOVS_BINARY_DIR} --prefix ${prefix} RESULT_VARIABLE rc
                OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installing sovs into ${prefix} failed (${rc})")
endif()
# The installed programs start from the prefix: their install RPATH finds the sovs libraries.
execute_process(COMMAND ${prefix}/bin/sovs-experiments --help RESULT_VARIABLE rc OUTPUT_VARIABLE help ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT help MATCHES "Usage: sovs-experiments")
  message(FATAL_ERROR "the installed sovs-experiments --help failed (${rc}): ${err}")
endif()
# The downstream project is built by sovs' compiler; a library built with the sanitizers needs their runtime (that
# compiler's) first in the program that loads it.
set(flags -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(SANITIZE)
  list(APPEND flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${DOWNSTREAM_SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
                        -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} ${flags} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the downstream project against ${prefix} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the downstream project failed (${rc})")
endif()
execute_process(COMMAND ${WORK_DIR}/build/downstream RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the downstream program failed (${rc})")
endif()
