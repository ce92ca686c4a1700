# SPDX-License-Identifier: GPL-3.0-or-later
# Helpers for building the sovs modules inside a ViSP source tree, as contrib modules (VISP_CONTRIB_MODULES_PATH set
# to the sovs "modules" folder). ViSP's own macros (vp_add_module(), vp_add_tests(), ...) define the module; these add
# what sovs needs on top: GoogleTest and the data folder for the tests.

set(SOVS_CONTRIB_DATA_DIR "${CMAKE_CURRENT_LIST_DIR}/../data")

# sovs_contrib_add_tests([DEPENDS_ON <visp modules>]): every test/**/*.cpp of the calling module, registered through
# ViSP's vp_add_tests() (one executable and one ctest entry per source), linked with GoogleTest, labelled "sovs" and
# built by the target sovs_contrib_tests.
macro(sovs_contrib_add_tests)
  if(BUILD_TESTS)
    find_package(GTest REQUIRED)
    vp_add_tests(${ARGN})
    if(NOT TARGET sovs_contrib_tests)
      add_custom_target(sovs_contrib_tests)
    endif()
    file(GLOB_RECURSE _sovs_tests "${CMAKE_CURRENT_LIST_DIR}/test/*.cpp")
    foreach(_src ${_sovs_tests})
      get_filename_component(_name ${_src} NAME_WE)
      if(TARGET ${_name})
        # ViSP links its tests with the plain target_link_libraries() signature; so must this.
        target_link_libraries(${_name} GTest::gtest GTest::gtest_main)
        target_compile_definitions(${_name} PRIVATE SOVS_DATA_DIR="${SOVS_CONTRIB_DATA_DIR}")
        set_tests_properties(${_name} PROPERTIES LABELS sovs)
        add_dependencies(sovs_contrib_tests ${_name})
      endif()
    endforeach()
  endif()
endmacro()
