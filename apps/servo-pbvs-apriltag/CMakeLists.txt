# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(servo-pbvs-apriltag main.cpp)
target_link_libraries(servo-pbvs-apriltag PRIVATE visp_sovs visp_robot_mujoco visp_tag_pose visp_vision_sim visp_study visp_gui
                                                  visp_io)
if(TARGET visp_sensor)
  target_link_libraries(servo-pbvs-apriltag PRIVATE visp_sensor)
endif()
find_package(OpenCV QUIET COMPONENTS videoio)
if(OpenCV_FOUND)
  target_link_libraries(servo-pbvs-apriltag PRIVATE ${OpenCV_LIBS})
  target_compile_definitions(servo-pbvs-apriltag PRIVATE SOVS_HAVE_OPENCV_VIDEOIO)
endif()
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
  # A saturation far below the law's speeds acts on every command, and the program says so.
  add_test(NAME servo-pbvs-apriltag-saturation
           COMMAND servo-pbvs-apriltag --robot camera-sim --law FO --max-velocity 0.05 30 --duration 1 --no-display
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-saturation.csv)
  set_tests_properties(servo-pbvs-apriltag-saturation PROPERTIES PASS_REGULAR_EXPRESSION
                       "; 20 commands saturated to 0.05 m/s, 30 deg/s")
  # The paper's printed kd = 0.5: without the constraints the tag leaves the image (at 1.1 s); with the joint velocity
  # commands of --limits-mode qp it is seen in every image and never closer to the border than at the start (7.7 px).
  add_test(NAME servo-pbvs-apriltag-kd05-loses-the-tag
           COMMAND servo-pbvs-apriltag --robot gen3 --law SO-Lv --kd 0.5 --duration 5 --no-display
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-kd05.csv)
  set_tests_properties(servo-pbvs-apriltag-kd05-loses-the-tag PROPERTIES PASS_REGULAR_EXPRESSION
                       "; tag lost in [1-9][0-9]* of 100 images")
  add_test(NAME servo-pbvs-apriltag-kd05-qp-keeps-the-tag
           COMMAND servo-pbvs-apriltag --robot gen3 --law SO-Lv --kd 0.5 --duration 5 --no-display --limits-mode qp
                   --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-kd05-qp.csv)
  set_tests_properties(servo-pbvs-apriltag-kd05-qp-keeps-the-tag PROPERTIES PASS_REGULAR_EXPRESSION
                       "; tag lost in 0 of 100 images, its corners 7\\.7[0-9]* px from the image border at the closest; limits qp: [1-9]")
  # ... and converges within 30 s (22.3 s to 2 mm and 0.5 deg); at the default gains the rows do not act.
  add_test(NAME servo-pbvs-apriltag-kd05-qp-converges
           COMMAND servo-pbvs-apriltag --robot gen3 --law SO-Lv --kd 0.5 --duration 30 --no-display --limits-mode qp
                   --check --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-kd05-qp-30s.csv)
  add_test(NAME servo-pbvs-apriltag-gen3-qp
           COMMAND servo-pbvs-apriltag --robot gen3-sim --law SO-Lv --feature L1 --duration 5 --no-display --check
                   --limits-mode qp --csv ${CMAKE_CURRENT_BINARY_DIR}/servo-pbvs-apriltag-gen3-qp.csv)
  # (the exit status of --check still counts beside a FAIL_REGULAR_EXPRESSION)
  set_tests_properties(servo-pbvs-apriltag-gen3-qp PROPERTIES FAIL_REGULAR_EXPRESSION "limits qp: [1-9]")
  set_tests_properties(servo-pbvs-apriltag-gen3 servo-pbvs-apriltag-camera servo-pbvs-apriltag-saturation
                       servo-pbvs-apriltag-kd05-loses-the-tag servo-pbvs-apriltag-kd05-qp-keeps-the-tag
                       servo-pbvs-apriltag-kd05-qp-converges servo-pbvs-apriltag-gen3-qp PROPERTIES LABELS apps)
endif()

if(BUILD_TESTS)
  # Bad values are refused with the option and the value in the message, not only the usage.
  function(servo_refuses name expected)
    sovs_add_refusal_test(servo-pbvs-apriltag-refuses-${name} servo-pbvs-apriltag "${expected}" --no-display ${ARGN})
  endfunction()
  servo_refuses(robot "\"ur5\" is neither an arm name (gen3, ur5e, panda) nor an MJCF file" --robot ur5)
  servo_refuses(robot-file "\"/nonexistent.xml\" is neither an arm name" --robot /nonexistent.xml)
  servo_refuses(camera-site "no site \"lens\" in" --robot gen3 --camera-site lens)
  servo_refuses(camera-site-camera-sim "--camera-site lens: --robot camera-sim has no arm" --robot camera-sim
                --camera-site lens)
  servo_refuses(law "--law: unknown value 'PID'" --law PID)
  servo_refuses(feature "--feature: unknown value 'L3'" --feature L3)
  servo_refuses(duration "--duration -1 is out of bounds: 0 < T <= 3600" --duration -1)
  servo_refuses(max-velocity "--max-velocity vr 0 is out of bounds: 0 < vr <= 720" --max-velocity 0.5 0)
  servo_refuses(tag-size "--tag-size 0 is out of bounds: 0.0001 <= size <= 1" --tag-size 0)
  servo_refuses(tag-id "--tag-id 600 is out of bounds: integer 0 to 586" --tag-id 600)
  servo_refuses(kp "--kp -3 is out of bounds: 0 < kp <= 40" --kp -3)
  servo_refuses(kd "--kd expects a number, got 'nan'" --kd nan)
  servo_refuses(fo-kd "--kd 1: the FO law has no derivative gain" --law FO --kd 1)
  servo_refuses(cdMo "--cdMo z -0.3 is out of bounds" --cdMo 0 0 -0.3 0 0 0)
  servo_refuses(cdMo-count "option --cdMo needs 6 value(s)" --cdMo 0 0)
  servo_refuses(source "--source: 'usb' is none of" --source usb)
  servo_refuses(source-opencv "--source opencv:N expects an integer, got 'abc'" --source opencv:abc)
  servo_refuses(intrinsics "--intrinsics: '/nonexistent.xml' does not exist" --intrinsics /nonexistent.xml)
  servo_refuses(limits-mode "--limits-mode: unknown value 'scale' (expected none, qp)" --limits-mode scale)
  servo_refuses(limits-mode-camera-sim "--limits-mode qp: --robot camera-sim has no arm" --robot camera-sim
                --limits-mode qp)
  servo_refuses(visibility-margin "--visibility-margin -1 is out of bounds: 0 <= PX <= 200" --limits-mode qp
                --visibility-margin -1)
  servo_refuses(visibility-margin-absurd "--visibility-margin 1e6 is out of bounds: 0 <= PX <= 200" --limits-mode qp
                --visibility-margin 1e6)
  servo_refuses(visibility-margin-nan "--visibility-margin expects a number, got 'nan'" --limits-mode qp
                --visibility-margin nan)
  servo_refuses(visibility-margin-text "--visibility-margin expects a number, got 'wide'" --limits-mode qp
                --visibility-margin wide)
  servo_refuses(visibility-margin-without-qp "--visibility-margin 30: the margin applies with --limits-mode qp only"
                --visibility-margin 30)
  servo_refuses(unknown-option "unknown option '--bogus'" --bogus)
  servo_refuses(log-not-written "cannot write /nonexistent-folder/log.csv" --csv /nonexistent-folder/log.csv
                --robot camera-sim --duration 0.1)
endif()
