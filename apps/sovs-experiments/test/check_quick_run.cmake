# SPDX-License-Identifier: GPL-3.0-or-later
# Runs sovs-experiments on two scenarios twice with the same seed and checks metrics.csv; every output file of the
# two runs (metrics.csv, each run's CSV, report.md) must be byte-identical.
file(REMOVE_RECURSE ${WORK_DIR})
foreach(run a b)
  execute_process(COMMAND ${EXE} --scenario fixed-L2,tracking-L2 --noise 0,1 --seed 3 --duration 2 --no-plots --quiet
                          --out ${WORK_DIR}/${run} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sovs-experiments failed (${rc}) in run ${run}")
  endif()
endforeach()

file(GLOB outputs RELATIVE ${WORK_DIR}/a ${WORK_DIR}/a/*.csv ${WORK_DIR}/a/*.md)
list(LENGTH outputs n_outputs)
if(n_outputs LESS 24)
  message(FATAL_ERROR "expected metrics.csv, report.md and 22 run files, found ${n_outputs}: ${outputs}")
endif()
foreach(file ${outputs})
  file(SHA256 ${WORK_DIR}/a/${file} hash_a)
  if(NOT EXISTS ${WORK_DIR}/b/${file})
    message(FATAL_ERROR "the second run did not write ${file}")
  endif()
  file(SHA256 ${WORK_DIR}/b/${file} hash_b)
  if(NOT hash_a STREQUAL hash_b)
    message(FATAL_ERROR "the same seed gave a different ${file}")
  endif()
endforeach()

file(STRINGS ${WORK_DIR}/a/metrics.csv rows_a)

list(GET rows_a 0 header)
foreach(column scenario controller feature edot noise seed t_conv err_t_final err_r_final rms_err_t rms_err_r
               path_ratio tau_tv tau_max dq_peak_ratio tau_peak_ratio sigma_min_J ok)
  string(REGEX MATCH "(^|,)${column}(,|$)" found "${header}")
  if(NOT found)
    message(FATAL_ERROR "metrics.csv has no column '${column}': ${header}")
  endif()
endforeach()

# fixed-L2: FO, FOFF, SO with Lv and observer; tracking-L2: FO, FOFF, SO with Lv, Lv-sd, fd, motion and observer; each
# noise-free and noisy.
list(LENGTH rows_a n)
math(EXPR n_runs "${n} - 1")
if(NOT n_runs EQUAL 22)
  message(FATAL_ERROR "expected 22 runs in metrics.csv, got ${n_runs}")
endif()
foreach(expected "fixed-L2,FO,L2,-,0,3" "fixed-L2,FOFF,L2,-,1,3" "fixed-L2,SO,L2,Lv,1,3" "fixed-L2,SO,L2,observer,1,3"
                 "tracking-L2,SO,L2,Lv-sd,0,3" "tracking-L2,SO,L2,fd,1,3" "tracking-L2,FOFF,L2,-,1,3"
                 "tracking-L2,SO,L2,motion,1,3" "tracking-L2,SO,L2,observer,0,3")
  string(FIND "${rows_a}" "${expected}," pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "metrics.csv has no row '${expected}'")
  endif()
endforeach()
string(REGEX MATCH "nan|inf" bad "${rows_a}")
if(bad)
  message(FATAL_ERROR "metrics.csv holds a non-finite value: ${rows_a}")
endif()
list(REMOVE_AT rows_a 0)
foreach(row ${rows_a})
  string(REGEX MATCH "[^,]+\\.csv$" series "${row}")
  if(NOT series OR NOT EXISTS ${WORK_DIR}/a/${series})
    message(FATAL_ERROR "missing time series '${series}' of row ${row}")
  endif()
endforeach()
