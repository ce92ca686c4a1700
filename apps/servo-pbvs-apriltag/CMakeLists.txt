add_executable(servo-pbvs-apriltag main.cpp)
target_link_libraries(servo-pbvs-apriltag PRIVATE visp_sovs visp_robot_mujoco visp_vision_sim visp_gui visp_io)
if(TARGET visp_sensor)
  target_link_libraries(servo-pbvs-apriltag PRIVATE visp_sensor)
endif()
find_package(OpenCV QUIET COMPONENTS videoio)
if(OpenCV_FOUND)
  target_link_libraries(servo-pbvs-apriltag PRIVATE ${OpenCV_LIBS})
  target_compile_definitions(servo-pbvs-apriltag PRIVATE SOVS_HAVE_OPENCV_VIDEOIO)
endif()
target_compile_options(servo-pbvs-apriltag PRIVATE -Wall -Wextra)
target_compile_definitions(servo-pbvs-apriltag PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
install(TARGETS servo-pbvs-apriltag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTS)
  # Headless runs on the simulated pair; --check fails the run unless the measured error ends below 2 mm and 0.5 deg.
  add_test(NAME servo-pbvs-apriltag-gen3
           COMMAND servo-pbvs-apriltag --robot gen3-sim --law SO-Lv --feature L1 --duration 5 --no-display --check
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-gen3.csv)
  add_test(NAME servo-pbvs-apriltag-camera
           COMMAND servo-pbvs-apriltag --robot camera-sim --law SO-fd --feature L2 --duration 5 --no-display --check
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-camera.csv)
  set_tests_properties(servo-pbvs-apriltag-gen3 servo-pbvs-apriltag-camera PROPERTIES LABELS apps)
endif()
