# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: the second-order control law, the tag pose estimator, the option parser of sovs-experiments and its
# merge of shards.
# With SOVS_FUZZ (clang) each is a libFuzzer binary, which scripts/run-fuzz runs; with BUILD_TESTS, each replays its
# seed corpus (corpus/<target>) and its regression inputs (regressions/<target>, what fuzzing found) as a ctest case,
# through libFuzzer or, without SOVS_FUZZ, through replayInputs.cpp.
function(sovs_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  if(SOVS_FUZZ)
    add_executable(${name} ${name}.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # libFuzzer runs each file given on its command line once: the ctest case replays every committed input.
    file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/* ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
    set(replay ${name} -detect_leaks=0 ${inputs})
  else()
    add_executable(${name} ${name}.cpp replayInputs.cpp)
    set(replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
  endif()
  if(BUILD_TESTS)
    add_test(NAME ${name} COMMAND ${replay})
    set_tests_properties(${name} PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_definitions(${name} PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
endfunction()

sovs_add_fuzzer(fuzzServoSecondOrder LIBS visp_sovs)
sovs_add_fuzzer(fuzzTagPoseEstimator LIBS visp_tag_pose)
# The study library's option parser, its merge of shards and the CSV reader of sovs-video.
if(TARGET visp_study)
  sovs_add_fuzzer(fuzzExperimentOptions LIBS visp_study)
  sovs_add_fuzzer(fuzzMergeShards LIBS visp_study)
  sovs_add_fuzzer(fuzzRunLog LIBS visp_study)
endif()

if(SOVS_FUZZ AND BUILD_VISION_SIM)
  # Writes the seed corpus committed in corpus/ (rerun it when an input layout changes).
  # A tool run by hand: built only when asked for (cmake --build build-fuzz --target makeSeedCorpus).
  add_executable(makeSeedCorpus EXCLUDE_FROM_ALL makeSeedCorpus.cpp)
  target_link_libraries(makeSeedCorpus PRIVATE visp_vision_sim visp_tag_pose)
  if(TARGET visp_study)
    target_link_libraries(makeSeedCorpus PRIVATE visp_study)
    target_compile_definitions(makeSeedCorpus PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}" SOVS_HAVE_MERGE)
  endif()
endif()
