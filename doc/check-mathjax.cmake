# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that MathJax typeset the formulas of the built documentation: each page of PAGES (in HTML) is opened in
# headless Chromium, whose DOM after the scripts have run must hold MathJax's output and no raw TeX delimiter (\[,
# \( of Doxygen's \f[ and \f$) outside the script elements where MathJax keeps the source. Chromium is started with
# an argument vector under coreutils' timeout, which stops its whole process group at the limit.
# Usage: cmake -DHTML=<html dir> -DCHROMIUM=<chromium> -DPAGES=<page;...> -DWORK=<scratch dir> -P check-mathjax.cmake
if(NOT EXISTS ${HTML}/index.html)
  message("doc-mathjax: skipped, no documentation in ${HTML} (scripts/build-doc builds it and runs this test)")
  return()
endif()
if(NOT CHROMIUM OR NOT EXISTS ${CHROMIUM})
  message(FATAL_ERROR "doc-mathjax: no chromium (apt-get install chromium)")
endif()
find_program(TIMEOUT timeout REQUIRED)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(page ${PAGES})
  if(NOT EXISTS ${HTML}/${page})
    message(FATAL_ERROR "doc-mathjax: ${HTML}/${page} does not exist")
  endif()
  # A fresh profile per page, so that tests running at the same time never share one; root needs --no-sandbox.
  execute_process(
    COMMAND ${TIMEOUT} -k 10 120 ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run
            --user-data-dir=${WORK}/profile-${page} --virtual-time-budget=30000 --dump-dom file://${HTML}/${page}
    OUTPUT_FILE ${WORK}/${page}.dom
    ERROR_FILE ${WORK}/${page}.log
    RESULT_VARIABLE rc
    TIMEOUT 150)
  if(NOT rc EQUAL 0)
    file(READ ${WORK}/${page}.log log)
    message(FATAL_ERROR "doc-mathjax: chromium failed on ${page} (exit status ${rc}):\n${log}")
  endif()
  file(READ ${WORK}/${page}.dom dom)
  string(REGEX MATCHALL "class=\"MathJax_SVG(_Display)?\"" typeset "${dom}")
  list(LENGTH typeset n_typeset)
  if(n_typeset EQUAL 0)
    message(FATAL_ERROR "doc-mathjax: ${page}: no formula typeset by MathJax (no MathJax_SVG element; see ${WORK}/${page}.dom)")
  endif()
  if(dom MATCHES "class=\"MathJax_Error\"|Math Processing Error")
    message(FATAL_ERROR "doc-mathjax: ${page}: MathJax reports an error in a formula (see ${WORK}/${page}.dom)")
  endif()
  string(REGEX REPLACE "<script[^>]*>[^<]*</script>" "" text "${dom}")
  foreach(delimiter "\\[" "\\(")
    string(FIND "${text}" "${delimiter}" at)
    if(NOT at EQUAL -1)
      string(SUBSTRING "${text}" ${at} 80 context)
      message(FATAL_ERROR "doc-mathjax: ${page}: raw TeX left untypeset at \"${context}\" (see ${WORK}/${page}.dom)")
    endif()
  endforeach()
  message("doc-mathjax: ${page}: ${n_typeset} formulas typeset, no raw TeX left")
endforeach()
