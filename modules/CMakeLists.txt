# SPDX-License-Identifier: GPL-3.0-or-later
add_subdirectory(sovs)
add_subdirectory(tag_pose)
if(BUILD_ROBOT_MUJOCO)
  add_subdirectory(robot_mujoco)
endif()
if(BUILD_VISION_SIM)
  add_subdirectory(vision_sim)
endif()
# The study of the paper runs the simulated arm and the rendered camera.
if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  add_subdirectory(study)
endif()
