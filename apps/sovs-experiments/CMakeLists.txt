add_executable(sovs-experiments main.cpp study.cpp scenarios.cpp recorder.cpp torque_run.cpp output.cpp plots.cpp
                                report.cpp vision_run.cpp)
target_link_libraries(sovs-experiments PRIVATE visp_sovs visp_robot_mujoco visp_vision_sim visp_vs visp_io)
target_compile_options(sovs-experiments PRIVATE -Wall -Wextra)
target_compile_definitions(sovs-experiments PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
install(TARGETS sovs-experiments RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
