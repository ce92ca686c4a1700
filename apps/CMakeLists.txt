if(BUILD_ROBOT_MUJOCO)
  add_subdirectory(sovs-experiments)
endif()
