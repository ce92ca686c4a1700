# SPDX-License-Identifier: GPL-3.0-or-later
# sovs_define_module(<name> VISP <ViSP modules>... [LINK <other targets>...] [TESTS_NEED <targets>...]
#                    [BENCHMARKS_NEED <targets>...] [BENCHMARKS_EXCLUDE <regex>])
#
# Defines the sovs module <name> (library visp_<name>) from the calling folder's src/, include/, test/ and benchmark/,
# with its dependencies given once, in either of the two builds:
# - inside a ViSP source tree, as a contrib module (VISP_CONTRIB_MODULES_PATH=<sovs>/modules): ViSP's own
#   vp_add_module(), vp_create_module() and vp_add_tests(), as every ViSP module is built;
# - standalone, against an installed ViSP (the top-level CMakeLists.txt): sovs_add_module() and its tests and
#   benchmarks (cmake/sovsModule.cmake).
# VISP names the ViSP modules the library uses (visp_core, ...), LINK the other libraries (Eigen3::Eigen,
# mujoco::mujoco, ...; a contrib build takes Eigen from ViSP's own configuration), TESTS_NEED what the module's tests
# link besides the module, BENCHMARKS_NEED what its benchmarks link besides it. A macro, not a function: ViSP's
# vp_add_module() leaves the calling file with return() in its first pass, and its variables belong to that file.
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/sovsContribModule.cmake)
endif()

macro(sovs_define_module _sovs_name)
  cmake_parse_arguments(_SOVS "" "BENCHMARKS_EXCLUDE" "VISP;LINK;TESTS_NEED;BENCHMARKS_NEED" ${ARGN})
  if(COMMAND vp_add_module)
    set(_sovs_link ${_SOVS_LINK})
    set(_sovs_includes "")
    if("Eigen3::Eigen" IN_LIST _sovs_link)
      list(REMOVE_ITEM _sovs_link Eigen3::Eigen)
      set(_sovs_includes ${EIGEN3_INCLUDE_DIR})
    endif()
    vp_add_module(${_sovs_name} ${_SOVS_VISP})
    vp_glob_module_sources()
    vp_module_include_directories(${_sovs_includes})
    vp_create_module(${_sovs_link})
    sovs_contrib_add_tests(DEPENDS_ON ${_SOVS_TESTS_NEED})
  else()
    file(GLOB_RECURSE _sovs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    sovs_add_module(${_sovs_name} SOURCES ${_sovs_sources} DEPENDS ${_SOVS_VISP} ${_SOVS_LINK})
    sovs_add_module_tests(${_sovs_name} LIBS visp_${_sovs_name} ${_SOVS_TESTS_NEED})
    sovs_add_module_benchmarks(LIBS visp_${_sovs_name} ${_SOVS_BENCHMARKS_NEED} EXCLUDE "${_SOVS_BENCHMARKS_EXCLUDE}")
  endif()
endmacro()
