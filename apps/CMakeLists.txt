if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  add_subdirectory(sovs-experiments)
  add_subdirectory(servo-pbvs-apriltag)
endif()
