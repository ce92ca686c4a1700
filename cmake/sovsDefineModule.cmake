# SPDX-License-Identifier: GPL-3.0-or-later
# sovs_define_module(<name> VISP <ViSP modules>... [LINK <other targets>...] [USES_DATA] [TESTS_NEED <targets>...]
#                    [BENCHMARKS_NEED <targets>...] [BENCHMARKS_EXCLUDE <regex>] [EXPORT_ALL])
#
# Defines the sovs module <name> (library visp_<name>) from the calling folder's src/, include/, test/ and benchmark/,
# with its dependencies given once, in either of the two builds:
# - inside a ViSP source tree, as a contrib module (VISP_CONTRIB_MODULES_PATH=<sovs>/modules): ViSP's own
#   vp_add_module(), vp_create_module() and vp_add_tests(), as every ViSP module is built;
# - standalone, against an installed ViSP (the top-level CMakeLists.txt): sovs_add_module() and its tests and
#   benchmarks (cmake/sovsModule.cmake).
# VISP names the ViSP modules the library uses (visp_core, ...), LINK the other libraries (Eigen3::Eigen,
# mujoco::mujoco, ...; a contrib build takes Eigen from ViSP's own configuration), TESTS_NEED what the module's tests
# link besides the module, BENCHMARKS_NEED what its benchmarks link besides it; a sovs module among those that the
# standalone build leaves out (BUILD_ROBOT_MUJOCO or BUILD_VISION_SIM off) leaves out the tests or benchmarks.
# USES_DATA gives the library the data folder, the default of sovs::dataPath(). EXPORT_ALL, for a library whose
# declarations do not carry VISP_EXPORT (the study's, written for its programs), exports every symbol in the contrib
# build too, where ViSP compiles with -fvisibility=hidden. A macro, not a function: ViSP's
# vp_add_module() leaves the calling file with return() in its first pass, and its variables belong to that file.
if(COMMAND vp_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/sovsContribModule.cmake)
endif()

# _sovs_modules_built(<result> <targets>...): FALSE when one of the targets is a sovs module that an option of the
# standalone build leaves out (visp_robot_mujoco with BUILD_ROBOT_MUJOCO off, visp_vision_sim with BUILD_VISION_SIM).
function(_sovs_modules_built result)
  set(ok TRUE)
  foreach(target ${ARGN})
    if(target MATCHES "^visp_(.*)$")
      string(TOUPPER "${CMAKE_MATCH_1}" option)
      if(DEFINED BUILD_${option} AND NOT BUILD_${option})
        set(ok FALSE)
      endif()
    endif()
  endforeach()
  set(${result} ${ok} PARENT_SCOPE)
endfunction()

macro(sovs_define_module _sovs_name)
  cmake_parse_arguments(_SOVS "USES_DATA;EXPORT_ALL" "BENCHMARKS_EXCLUDE" "VISP;LINK;TESTS_NEED;BENCHMARKS_NEED" ${ARGN})
  if(COMMAND vp_add_module)
    set(_sovs_link ${_SOVS_LINK})
    set(_sovs_includes "")
    # list(FIND), not IN_LIST: ViSP 3.5's tree sets the policies of an older CMake.
    list(FIND _sovs_link Eigen3::Eigen _sovs_eigen)
    if(NOT _sovs_eigen EQUAL -1)
      list(REMOVE_ITEM _sovs_link Eigen3::Eigen)
      set(_sovs_includes ${EIGEN3_INCLUDE_DIR})
    endif()
    vp_add_module(${_sovs_name} ${_SOVS_VISP})
    vp_glob_module_sources()
    vp_module_include_directories(${_sovs_includes})
    vp_create_module(${_sovs_link})
    if(_SOVS_USES_DATA)
      target_compile_definitions(visp_${_sovs_name} PRIVATE SOVS_DATA_DIR="${SOVS_CONTRIB_DATA_DIR}")
    endif()
    if(_SOVS_EXPORT_ALL)
      target_compile_options(visp_${_sovs_name} PRIVATE -fvisibility=default)
    endif()
    sovs_contrib_add_tests(DEPENDS_ON ${_SOVS_TESTS_NEED})
  else()
    file(GLOB_RECURSE _sovs_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    sovs_add_module(${_sovs_name} SOURCES ${_sovs_sources} DEPENDS ${_SOVS_VISP} ${_SOVS_LINK})
    if(_SOVS_USES_DATA)
      target_compile_definitions(visp_${_sovs_name} PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
    endif()
    _sovs_modules_built(_sovs_tests_ok ${_SOVS_TESTS_NEED})
    if(_sovs_tests_ok)
      sovs_add_module_tests(${_sovs_name} LIBS visp_${_sovs_name} ${_SOVS_TESTS_NEED})
    endif()
    _sovs_modules_built(_sovs_benchmarks_ok ${_SOVS_BENCHMARKS_NEED})
    if(_sovs_benchmarks_ok)
      sovs_add_module_benchmarks(LIBS visp_${_sovs_name} ${_SOVS_BENCHMARKS_NEED} EXCLUDE "${_SOVS_BENCHMARKS_EXCLUDE}")
    endif()
  endif()
endmacro()
