# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(sovs VERSION 0.1.0 LANGUAGES CXX)

option(BUILD_TESTS "Build the GoogleTest suites and register them with ctest" ON)
option(BUILD_TUTORIALS "Build the tutorial executables" ON)
option(BUILD_APPS "Build the applications (sovs-experiments)" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(BUILD_ROBOT_MUJOCO "Build the MuJoCo-backed simulated arm module" ON)
option(BUILD_VISION_SIM "Build the rendered-AprilTag camera module" ON)
option(BUILD_ARM_RENDERER "Build vpMujocoArmRenderer (headless, EGL) and the videos of sovs-experiments, if EGL is found"
       ON)
option(BUILD_SHARED_LIBS "Build the modules as shared libraries, as ViSP does" ON)
option(SOVS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SOVS_FUZZ "Build the libFuzzer targets of test/fuzz, with AddressSanitizer and UBSan (clang only)" OFF)
# SOVS_FUZZ implies the sanitizers: with SOVS_SANITIZE and BUILD_TESTS too, one clang build serves the sanitized
# test suite and the fuzzers (.ci/run), and the libraries are instrumented once.
if(SOVS_FUZZ)
  set(SOVS_SANITIZE ON)
endif()
# The Python module (python/): on when Python 3 with NumPy and pybind11 are found, off by default under the
# sanitizers, whose ASan-built extension a plain python3 cannot load.
if(SOVS_SANITIZE)
  option(BUILD_PYTHON "Build the Python module sovs (pybind11)" OFF)
else()
  option(BUILD_PYTHON "Build the Python module sovs (pybind11)" ON)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ViSP's config sets C++17 and appends -fopenmp -fPIC to the global flags.
find_package(VISP 3.5 REQUIRED COMPONENTS visp_core visp_visual_features visp_vs visp_robot visp_vision visp_detection
                                          visp_io visp_gui)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# One set of warnings for every target of the tree: libraries, tests, benchmarks, programs and tutorials.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(SOVS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The instrumented builds compile at -O1 with line tables only (-g1), whatever the build type: the sanitizers'
  # reports keep their file:line stack traces, and an Eigen-heavy file compiles in a third to a half of the time of
  # -O2 -g.
  add_compile_options(-O1 -g1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # The refusal tests hand the library integers that name no enumerator (a hostile caller's vpRobotStateType 42,
    # say) to check that it refuses them; clang's -fsanitize=enum would stop at that load. GCC has no such check.
    add_compile_options(-fno-sanitize=enum)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # At -O1 GCC 12 reports maybe-uninitialized members inside libstdc++'s std::regex; the plain build keeps the
    # warning for sovs' own code.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(SOVS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOVS_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every target; the fuzzers themselves link -fsanitize=fuzzer (test/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
# Installed programs and libraries find the sovs libraries next to them, from any prefix: $ORIGIN for the libraries,
# $ORIGIN/<bin-to-lib> for the programs; the libraries' own dependencies (ViSP, MuJoCo) stay on the link path.
file(RELATIVE_PATH SOVS_BIN_TO_LIB "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${SOVS_BIN_TO_LIB};$ORIGIN")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
include(CMakePackageConfigHelpers)
include(cmake/sovsModule.cmake)

if(BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(STATUS "sovs: Google Benchmark not found (Debian: libbenchmark-dev): the benchmarks are not built")
    set(BUILD_BENCHMARKS OFF)
  endif()
endif()
# The arm renderer draws with MuJoCo's OpenGL renderer in an EGL context: no window system needed.
set(SOVS_HAVE_ARM_RENDERER OFF)
if(BUILD_ROBOT_MUJOCO AND BUILD_ARM_RENDERER)
  find_package(OpenGL COMPONENTS EGL)
  if(OpenGL_EGL_FOUND)
    set(SOVS_HAVE_ARM_RENDERER ON)
  else()
    message(STATUS "sovs: EGL not found (Debian: libegl-dev): no vpMujocoArmRenderer, no sovs-experiments --video")
  endif()
endif()

set(SOVS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(SOVS_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/sovs")

add_subdirectory(modules)
if(BUILD_APPS)
  add_subdirectory(apps)
endif()
if(BUILD_TUTORIALS)
  add_subdirectory(tutorial)
endif()
if(BUILD_TESTS)
  add_subdirectory(test)
endif()
if(BUILD_TESTS OR SOVS_FUZZ)
  add_subdirectory(test/fuzz)
endif()
if(BUILD_PYTHON)
  # Debian's interpreter carries python3-numpy and pybind11; one earlier on PATH (pyenv, say) may carry neither.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "sovs: Python 3 with NumPy or pybind11 not found (Debian: python3-dev, python3-numpy, "
                   "pybind11-dev): no Python module")
  endif()
endif()
# The documentation needs Doxygen, and the tutorials for its figures (tutorial 5 needs the arm renderer).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND BUILD_TUTORIALS AND SOVS_HAVE_ARM_RENDERER)
  add_subdirectory(doc)
else()
  message(STATUS "sovs: no doc target (needs Doxygen, the tutorials and the arm renderer)")
endif()

install(DIRECTORY data/ DESTINATION ${SOVS_INSTALL_DATA_DIR})
# The licence and the notices that the BSD-licensed sources of the data ask a binary distribution to carry.
install(FILES LICENSE NOTICE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(SOVS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sovs)
install(EXPORT sovsTargets NAMESPACE sovs:: DESTINATION ${SOVS_CMAKE_DIR})
configure_package_config_file(cmake/sovsConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sovsConfig.cmake
                              INSTALL_DESTINATION ${SOVS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sovsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sovsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sovsConfigVersion.cmake
        DESTINATION ${SOVS_CMAKE_DIR})
