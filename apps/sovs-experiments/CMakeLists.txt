add_executable(sovs-experiments main.cpp study.cpp scenarios.cpp recorder.cpp torque_run.cpp output.cpp plots.cpp
                                report.cpp vision_run.cpp arm.cpp)
target_link_libraries(sovs-experiments PRIVATE visp_sovs visp_robot_mujoco visp_vision_sim visp_vs visp_io)
target_compile_options(sovs-experiments PRIVATE -Wall -Wextra)
target_compile_definitions(sovs-experiments PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
install(TARGETS sovs-experiments RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTS)
  # --help lists every option group.
  add_test(NAME sovs-experiments-help COMMAND sovs-experiments --help)
  set_tests_properties(sovs-experiments-help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "--scenario.*--controller.*--feature.*--edot.*--noise.*--seeds.*--duration.*--servo-rate.*--out")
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
