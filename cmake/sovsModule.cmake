# sovs_add_module(<name> EXPORT_NAME <n> SOURCES ... DEPENDS ...)
# Builds library visp_<name> from modules/<name>/src, with public headers in modules/<name>/include, exported
# as sovs::<EXPORT_NAME> (sovs::<name> when not given).
function(sovs_add_module name)
  cmake_parse_arguments(M "" "EXPORT_NAME" "SOURCES;DEPENDS" ${ARGN})
  set(target visp_${name})
  add_library(${target} ${M_SOURCES})
  if(NOT M_EXPORT_NAME)
    set(M_EXPORT_NAME ${name})
  endif()
  add_library(sovs::${M_EXPORT_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${M_EXPORT_NAME} VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${M_DEPENDS})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  install(TARGETS ${target} EXPORT sovsTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# sovs_add_gtest(<name> <source> LIBS ... [LABELS ...])
# One executable per test source, registered with ctest under its own name, as ViSP does.
function(sovs_add_gtest name source)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# sovs_add_benchmark(<name> <source> LIBS ...)
function(sovs_add_benchmark name source)
  cmake_parse_arguments(B "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
endfunction()
