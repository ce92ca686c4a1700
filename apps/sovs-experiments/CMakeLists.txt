add_executable(sovs-experiments main.cpp study.cpp scenarios.cpp recorder.cpp torque_run.cpp output.cpp plots.cpp
                                report.cpp vision_run.cpp arm.cpp)
target_link_libraries(sovs-experiments PRIVATE visp_sovs visp_robot_mujoco visp_vision_sim visp_vs visp_io)
target_compile_options(sovs-experiments PRIVATE -Wall -Wextra)
target_compile_definitions(sovs-experiments PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
install(TARGETS sovs-experiments RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Videos of the runs (--video, sovs-video) when the arm renderer was built; otherwise --video says why it is missing.
if(SOVS_HAVE_ARM_RENDERER)
  # video.cpp compiled once for the two programs, the test and the benchmark.
  add_library(sovs-video-frames OBJECT video.cpp)
  target_link_libraries(sovs-video-frames PUBLIC visp_robot_mujoco visp_vision_sim visp_io)
  target_compile_options(sovs-video-frames PRIVATE -Wall -Wextra)
  target_link_libraries(sovs-experiments PRIVATE sovs-video-frames)
  add_executable(sovs-video video_main.cpp study.cpp scenarios.cpp)
  target_link_libraries(sovs-video PRIVATE sovs-video-frames)
  target_compile_options(sovs-video PRIVATE -Wall -Wextra)
  target_compile_definitions(sovs-video PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
  install(TARGETS sovs-video RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(BUILD_TESTS)
    # Videos of a short section III run and a short section IV run, checked with ffprobe and on decoded frames.
    sovs_add_gtest(testRunVideo testRunVideo.cpp LIBS sovs-video-frames LABELS app)
    target_sources(testRunVideo PRIVATE study.cpp scenarios.cpp)
    target_compile_definitions(testRunVideo PRIVATE SOVS_EXPERIMENTS_EXE="$<TARGET_FILE:sovs-experiments>"
                                                    SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/video-test")
    add_dependencies(testRunVideo sovs-experiments)
  endif()
  if(BUILD_BENCHMARKS)
    sovs_add_benchmark(benchmarkVideoFrame benchmarkVideoFrame.cpp LIBS sovs-video-frames)
    target_sources(benchmarkVideoFrame PRIVATE study.cpp scenarios.cpp)
    target_compile_definitions(benchmarkVideoFrame PRIVATE SOVS_EXPERIMENTS_EXE="$<TARGET_FILE:sovs-experiments>"
                                                           SOVS_BENCHMARK_DIR="${CMAKE_CURRENT_BINARY_DIR}/video-benchmark")
    add_dependencies(benchmarkVideoFrame sovs-experiments)
  endif()
else()
  target_sources(sovs-experiments PRIVATE video_unavailable.cpp)
  if(NOT BUILD_ARM_RENDERER)
    set(missing "sovs was configured with BUILD_ARM_RENDERER=OFF")
  else()
    set(missing "EGL was not found when sovs was configured (Debian: apt-get install libegl-dev libgl1-mesa-dri, then reconfigure)")
  endif()
  target_compile_definitions(sovs-experiments PRIVATE SOVS_VIDEO_MISSING="${missing}")
endif()

if(BUILD_TESTS)
  # --help lists every option group.
  add_test(NAME sovs-experiments-help COMMAND sovs-experiments --help)
  set_tests_properties(sovs-experiments-help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "--scenario.*--controller.*--feature.*--edot.*--noise.*--seeds.*--duration.*--servo-rate.*--out")
  # Without gnuplot on the PATH the study still runs and says, in one line, that it draws no figure.
  add_test(NAME sovs-experiments-without-gnuplot
           COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent $<TARGET_FILE:sovs-experiments> --scenario fixed-L1
                   --controller SO --noise 0 --duration 0.2 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/without-gnuplot)
  set_tests_properties(sovs-experiments-without-gnuplot PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "gnuplot not found, no figures drawn")
  # A bad option is refused with a message naming it.
  add_test(NAME sovs-experiments-bad-option COMMAND sovs-experiments --controller PID)
  set_tests_properties(sovs-experiments-bad-option PROPERTIES LABELS app WILL_FAIL TRUE)
  add_test(NAME sovs-experiments-bad-option-message COMMAND sovs-experiments --controller PID)
  set_tests_properties(sovs-experiments-bad-option-message PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "unknown value 'PID'")
  # A quick run of one scenario, twice with the same seed: metrics.csv has every row and column asked for, finite
  # values, and the same numbers both times.
  add_test(NAME sovs-experiments-quick-run
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sovs-experiments> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/quick-run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_run.cmake)
  set_tests_properties(sovs-experiments-quick-run PROPERTIES LABELS app TIMEOUT 600)
endif()
